// The time slider of a fleet and its play / pause button: the slider runs from 0 to the last
// arrival; playing advances it so that the whole flight takes PLAY_SECONDS of wall time, and
// stops at the end (play again starts over).

const PLAY_SECONDS = 20;

export class Timeline {
  // elements: {panel, slider, play}; onTime(t) is called whenever the time changes.
  constructor({ panel, slider, play }, onTime) {
    Object.assign(this, { panel, slider, play, onTime });
    this.playing = false;
    slider.addEventListener("input", () => { this.pause(); this.onTime(this.time()); });
    play.addEventListener("click", () => (this.playing ? this.pause() : this.start()));
  }

  time() {
    return Number(this.slider.value);
  }

  // Shows the timeline for flights ending at `end` seconds (hides it when there is no fleet) and
  // sets the time to t.
  reset(end, t) {
    this.pause();
    this.end = end;
    this.panel.hidden = !(end > 0);
    this.slider.max = String(end > 0 ? end : 1);
    this.set(Math.min(Math.max(t, 0), end > 0 ? end : 0));
  }

  set(t) {
    this.slider.value = String(t);
    this.onTime(this.time());
  }

  start() {
    if (this.time() >= this.end) this.set(0);
    this.playing = true;
    this.play.textContent = "Pause";
    let last = performance.now();
    const step = (now) => {
      if (!this.playing) return;
      const t = Math.min(this.end, this.time() + ((now - last) / 1000) * (this.end / PLAY_SECONDS));
      last = now;
      this.set(t);
      if (t >= this.end) this.pause();
      else requestAnimationFrame(step);
    };
    requestAnimationFrame(step);
  }

  pause() {
    this.playing = false;
    this.play.textContent = "Play";
  }
}
