"""The problems of pygmo's tutorials ("Coding a simple User Defined Problem", "Coding a User
Defined Problem with constraints (NLP)", "Batch fitness evaluations"), copied as they are but for
the gradient, which there calls pygmo itself (pg.estimate_gradient_h): here it is the analytic
one, or a central difference in numpy."""

from math import exp

import numpy as np


class sphere_function:
    def __init__(self, dim):
        self.dim = dim

    def fitness(self, x):
        return [sum(x*x)]

    def get_bounds(self):
        return ([-1] * self.dim, [1] * self.dim)

    def get_name(self):
        return "Sphere Function"

    def get_extra_info(self):
        return "\tDimensions: " + str(self.dim)


class sphere_function_with_gradient(sphere_function):
    def gradient(self, x):
        return 2 * x


def central_difference(fitness, x, h=1e-7):
    """pg.estimate_gradient_h's layout: the dense Jacobian of the fitness vector, row-major."""
    rows = []
    for i in range(len(x)):
        step = np.zeros(len(x))
        step[i] = h
        rows.append((np.asarray(fitness(x + step)) - np.asarray(fitness(x - step))) / (2 * h))
    return np.array(rows).T.ravel()


class my_constrained_udp:
    def fitness(self, x):
        obj = 0
        for i in range(3):
            obj += (x[2*i-2]-3)**2 / 1000. - (x[2*i-2]-x[2*i-1]) + exp(20.*(x[2*i - 2]-x[2*i-1]))
        ce1 = 4*(x[0]-x[1])**2+x[1]-x[2]**2+x[2]-x[3]**2
        ce2 = 8*x[1]*(x[1]**2-x[0])-2*(1-x[1])+4*(x[1]-x[2])**2+x[0]**2+x[2]-x[3]**2+x[3]**2
        ce3 = 8*x[2]*(x[2]**2-x[1])-2*(1-x[2])+4*(x[2]-x[3])**2+x[1]**2-x[0]+x[3]-x[4]**2+x[0]**2+x[4]-x[5]**2
        ce4 = 8*x[3]*(x[3]**2-x[2])-2*(1-x[3])+4*(x[3]-x[4])**2+x[2]**2-x[1]+x[4]-x[5]**2+x[1]**2+x[5]-x[0]
        ci1 = 8*x[4]*(x[4]**2-x[3])-2*(1-x[4])+4*(x[4]-x[5])**2+x[3]**2-x[2]+x[5]+x[2]**2-x[1]
        ci2 = -(8*x[5] * (x[5]**2-x[4])-2*(1-x[5]) +x[4]**2-x[3]+x[3]**2 - x[4])
        return [obj, ce1,ce2,ce3,ce4,ci1,ci2]

    def get_bounds(self):
        return ([-5]*6,[5]*6)

    def get_nic(self):
        return 2

    def get_nec(self):
        return 4

    def gradient(self, x):
        return central_difference(lambda x: self.fitness(x), x)


class sphere_function_batch(sphere_function):
    def batch_fitness(self, dvs):
        return np.sum(dvs.reshape(-1, self.dim) ** 2, axis=1)
