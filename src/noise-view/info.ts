// The noise view's info box, made at boot so a step's text has a place before the view's input loads.

/** The info box: the step's text (src/model/steps.ts), the cursor's readout, the stored slice's cost. */
export class ExplorerInfo {
  readonly element = document.createElement('div');
  private readonly step = document.createElement('p');
  private readonly cursor = document.createElement('p');
  private readonly storage = document.createElement('p');

  constructor(parent: HTMLElement) {
    this.element.id = 'explorer-info';
    this.step.className = 'step';
    this.cursor.className = 'cursor';
    this.storage.className = 'storage';
    this.cursor.textContent = 'Drag to pan; the wheel or a pinch zooms. The value under the cursor shows here.';
    this.element.append(this.step, this.cursor, this.storage);
    this.element.hidden = true;
    parent.append(this.element);
  }

  showStep(text: string): void {
    this.step.textContent = text;
    this.step.hidden = text === '';
  }

  showCursor(text: string): void {
    this.cursor.textContent = text;
  }

  showStorage(text: string): void {
    this.storage.textContent = text;
    this.storage.hidden = text === '';
  }
}
