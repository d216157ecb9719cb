// weft.js: the error type, and the did-you-mean hints of every name error.
// One module of weft.js, by concern; web/weft.js re-exports its API.
import * as abi from '../weft-abi.js';

/** The manifest format this module reads, bind groups of the engine ABI, bytes per vertex
 * and the file-name hash length: the contract's (web/weft-abi.js, generated from Rust). */
export const { FORMAT_VERSION, GROUP_FRAME, GROUP_MATERIAL, GROUP_DRAW, FILE_HASH_DIGITS, VERTEX_STRIDE } = abi;

/** Every error weft.js throws: `kind` names the class (the Rust runtime's `Error` variant). */
export class WeftError extends Error {
  constructor(kind, message) {
    super(message);
    this.name = 'WeftError';
    this.kind = kind;
  }
}

// ---------------------------------------------------------------------------------------
// Names and hints

/** Optimal string alignment distance (insertions, deletions, substitutions and swaps of
 * neighbours each cost 1): weft_interface::edit_distance. */
export function editDistance(a, b) {
  const A = [...a], B = [...b];
  const d = Array.from({ length: A.length + 1 }, (_, i) => [i, ...Array(B.length).fill(0)]);
  for (let j = 0; j <= B.length; j++) d[0][j] = j;
  for (let i = 1; i <= A.length; i++) {
    for (let j = 1; j <= B.length; j++) {
      let v = Math.min(d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (A[i - 1] !== B[j - 1] ? 1 : 0));
      if (i > 1 && j > 1 && A[i - 1] === B[j - 2] && A[i - 2] === B[j - 1]) v = Math.min(v, d[i - 2][j - 2] + 1);
      d[i][j] = v;
    }
  }
  return d[A.length][B.length];
}

/** The known name closest to `name`, or null: weft_interface::did_you_mean (distance at
 * most a third of the length, at least 1; ties to the first in code-point order). */
export function didYouMean(name, known) {
  const limit = Math.max(Math.floor([...name].length / 3), 1);
  let best = null;
  for (const k of known) {
    const d = editDistance(name, k);
    if (d <= limit && (best === null || d < best[0] || (d === best[0] && k < best[1]))) best = [d, k];
  }
  return best ? best[1] : null;
}

/** " (did you mean `x`?)" when a close name exists (the Rust runtime's rule). */
export function hint(name, known) {
  const k = didYouMean(name, known);
  return k === null ? '' : ` (did you mean \`${k}\`?)`;
}
