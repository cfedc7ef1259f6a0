// The update-duration strip: one bar per frame message received (its frame's time-critical
// update, thesis eq. 1), red when it took longer than the frame period, with the period drawn.
export class StatsStrip {
  private values: number[] = [];
  private late: boolean[] = [];
  private periodMs = 20;
  private ctx: CanvasRenderingContext2D;

  constructor(private canvas: HTMLCanvasElement) {
    this.ctx = canvas.getContext("2d")!;
  }

  setPeriod(ms: number): void {
    this.periodMs = ms;
  }

  push(updateMs: number, late: boolean): void {
    this.values.push(updateMs);
    this.late.push(late);
    const keep = this.canvas.width / 2;
    if (this.values.length > keep) {
      this.values.splice(0, this.values.length - keep);
      this.late.splice(0, this.late.length - keep);
    }
    this.draw();
  }

  private draw(): void {
    const { width, height } = this.canvas;
    const c = this.ctx;
    c.clearRect(0, 0, width, height);
    const top = this.periodMs * 1.5; // longer updates are drawn full height, in red
    const y = (ms: number) => height - (ms / top) * height;
    for (let i = 0; i < this.values.length; i++) {
      const v = this.values[i];
      c.fillStyle = v > this.periodMs || this.late[i] ? "#ef4444" : "#60a5fa";
      const h = Math.max(1, height - y(Math.min(v, top)));
      c.fillRect(i * 2, height - h, 2, h);
    }
    c.strokeStyle = "#fbbf24";
    c.beginPath();
    c.moveTo(0, y(this.periodMs));
    c.lineTo(width, y(this.periodMs));
    c.stroke();
    c.fillStyle = "#e5e7eb";
    c.font = "10px sans-serif";
    c.fillText(`${this.periodMs.toFixed(0)} ms`, 2, Math.max(10, y(this.periodMs) - 2));
  }
}
