"""The paper's UAV path problem from Python: AOQPIO then BOBYQA on map 1, the same bits as

    build/bin/columba run --problem uav_path --problem-opt map=map1 \
        --solver "aoqpio[evaluations=25000] -> nlopt:LN_BOBYQA" --seed 2019 --budget-evals 30000

    PYTHONPATH=build/python /usr/bin/python3 examples/python/uav_path.py
"""

import columba


def main(budget=30000, swarm=25000):
    uav = columba.Problem("uav_path", map="map1")
    result = columba.run(uav, f"aoqpio[evaluations={swarm}] -> nlopt:LN_BOBYQA", seed=2019,
                         budget_evals=budget)
    report = result.report
    print(f"{uav.extra_info}: cost {result.cost:.10g}, path length {report['path_length']:.6g} m,"
          f" feasible {report['feasible']}")
    for x, y, z in report["waypoints"]:
        print(f"  waypoint {x:9.3f} {y:9.3f} {z:8.3f}")
    return result


if __name__ == "__main__":
    main()
