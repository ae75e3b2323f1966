// Targets, and the tables that show them: a row is a measure, its value at each size, its target
// (a goal) and how a value is written. judge says whether a value meets its target.
export const sizeName = (size) => size.replace('x', '×');
// The levels' targets; `at`: at those sizes only.
export const ISSUE_SIZES = ['640x360', '1280x720'];
export const goal = (op, value, { at = null, text = `${op} ${value}` } = {}) => ({
  op,
  value,
  at,
  text: at ? `${text} at ${at.map(sizeName).join(' and ')}` : text,
});
const MET = { '≥': (v, t) => v >= t, '≤': (v, t) => v <= t, '<': (v, t) => v < t, '=': (v, t) => v === t };

// How the tables write words and numbers.
export const cap = (s) => s[0].toUpperCase() + s.slice(1);
export const fixed =
  (digits, unit = '') =>
  (v) =>
    `${v.toFixed(digits)}${unit}`;

/**
 * The value at a size, and whether it meets the row's target there (null: no target there, or not
 * measured). A measure that gave no number (NaN, null in the JSON: nothing to measure) misses it.
 */
export function judge(row, size) {
  const value = row.value(size);
  const applies =
    row.target && (!row.target.at || row.target.at.includes(size)) && (typeof value === 'number' || value === null);
  return { value, met: applies ? Number.isFinite(value) && MET[row.target.op](value, row.target.value) : null };
}

/** A row a measure, a column a size; a value marked ✓ or ✗ where its row's target applies there. */
export function targetTable(rows, sizes) {
  const cell = (row, size) => {
    const { value, met } = judge(row, size);
    if (typeof value === 'string') return value;
    const mark = met === null ? '' : met ? ' ✓' : ' ✗';
    return Number.isFinite(value) ? `${row.format(value)}${mark}` : `—${mark}`;
  };
  return [
    `| Measure | Target | ${sizes.map(sizeName).join(' | ')} |`,
    `| --- | --- |${' ---: |'.repeat(sizes.length)}`,
    ...rows.map(
      (row) => `| ${row.measure} | ${row.target?.text ?? ''} | ${sizes.map((s) => cell(row, s)).join(' | ')} |`,
    ),
  ].join('\n');
}
