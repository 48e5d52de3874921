// Numbers and strings written as Python writes them (pure): format(x, ".6g"), repr(x).
//
// The app's texts are made by Python's format specifications; the engine must write the
// same characters. JavaScript's toFixed/toExponential round exact ties away from zero,
// Python to even, so the digits are rounded here from the exact decimal expansion.

/** Exact decimal digits of |x| (finite, non-zero): {digits, exp} with x = 0.d1d2... x 10^(exp+1). */
function exactDigits(x) {
  const s = Math.abs(x).toExponential(100);
  const [mant, e] = s.split("e");
  const digits = mant.replace(".", "").replace(/0+$/, "") || "0";
  return { digits, exp: Number(e) };
}

/** Round the digit string to `n` significant digits, half to even: {digits, exp}. */
function roundDigits(d, exp, n) {
  if (n <= 0) n = 1;
  if (d.length <= n) return { digits: d.padEnd(n, "0"), exp };
  const head = d.slice(0, n);
  const rest = d.slice(n);
  let up = false;
  if (rest[0] > "5") up = true;
  else if (rest[0] === "5") {
    up = /[1-9]/.test(rest.slice(1)) || Number(head[n - 1]) % 2 === 1;
  }
  if (!up) return { digits: head, exp };
  const arr = head.split("").map(Number);
  let i = n - 1;
  while (i >= 0) {
    arr[i] += 1;
    if (arr[i] < 10) break;
    arr[i] = 0;
    i--;
  }
  if (i < 0) return { digits: `1${arr.join("")}`.slice(0, n), exp: exp + 1 };
  return { digits: arr.join(""), exp };
}

/** Round to `f` digits after the point, half to even: the digit string of the integer
 * round(|x| * 10^f) (no sign). */
function fixedDigits(x, f) {
  if (x === 0) return "0";
  const { digits, exp } = exactDigits(x);
  const n = exp + 1 + f; // significant digits kept
  if (n < 0) return "0";
  if (n === 0) {
    // 0.00d...: rounds to 1 unit if the value is above half a unit
    const up = digits[0] > "5" || (digits[0] === "5" && /[1-9]/.test(digits.slice(1)));
    return up ? "1" : "0";
  }
  const r = roundDigits(digits, exp, n);
  const total = r.exp + 1 + f; // digits of the integer
  return r.digits.padEnd(total, "0").slice(0, Math.max(total, 1)) || "0";
}

function signOf(x) {
  return x < 0 || Object.is(x, -0) ? "-" : "";
}

function special(x) {
  if (Number.isNaN(x)) return "nan";
  if (x === Infinity) return "inf";
  if (x === -Infinity) return "-inf";
  return null;
}

/** Python's format(x, f".{prec}f"). */
export function formatF(x, prec) {
  const sp = special(x);
  if (sp) return sp;
  const digits = fixedDigits(x, prec).padStart(prec + 1, "0");
  const int = digits.slice(0, digits.length - prec);
  const frac = digits.slice(digits.length - prec);
  return `${signOf(x)}${int}${prec > 0 ? `.${frac}` : ""}`;
}

function expText(e) {
  return `e${e < 0 ? "-" : "+"}${String(Math.abs(e)).padStart(2, "0")}`;
}

/** Python's format(x, f".{prec}e"). */
export function formatE(x, prec) {
  const sp = special(x);
  if (sp) return sp;
  if (x === 0) return `${signOf(x)}${prec > 0 ? `0.${"0".repeat(prec)}` : "0"}e+00`;
  const { digits, exp } = exactDigits(x);
  const r = roundDigits(digits, exp, prec + 1);
  const m = prec > 0 ? `${r.digits[0]}.${r.digits.slice(1)}` : r.digits[0];
  return `${signOf(x)}${m}${expText(r.exp)}`;
}

/** Python's format(x, f".{prec}g") (prec 6 for the bare "g"). */
export function formatG(x, prec = 6) {
  const sp = special(x);
  if (sp) return sp;
  const p = prec === 0 ? 1 : prec;
  if (x === 0) return `${signOf(x)}0`;
  const { digits, exp } = exactDigits(x);
  const r = roundDigits(digits, exp, p);
  const trim = (s) => (s.includes(".") ? s.replace(/\.?0+$/, "") : s);
  if (r.exp < -4 || r.exp >= p) {
    const m = p > 1 ? `${r.digits[0]}.${r.digits.slice(1)}` : r.digits[0];
    return `${signOf(x)}${trim(m)}${expText(r.exp)}`;
  }
  return trim(formatF(x, p - 1 - r.exp));
}

/** Python's repr(float(x)): the shortest text that reads back as x. */
export function reprFloat(x) {
  const sp = special(x);
  if (sp) return sp;
  if (x === 0) return Object.is(x, -0) ? "-0.0" : "0.0";
  const [mant, e] = Math.abs(x).toExponential().split("e");
  const digits = mant.replace(".", "");
  const exp = Number(e);
  const sign = x < 0 ? "-" : "";
  if (exp < -4 || exp >= 16) {
    const m = digits.length > 1 ? `${digits[0]}.${digits.slice(1)}` : digits;
    return `${sign}${m}${expText(exp)}`;
  }
  if (exp < 0) return `${sign}0.${"0".repeat(-exp - 1)}${digits}`;
  const int = digits.slice(0, exp + 1).padEnd(exp + 1, "0");
  const frac = digits.slice(exp + 1);
  return `${sign}${int}.${frac || "0"}`;
}

/** Python's repr(s) of a str. */
export function reprStr(s) {
  const q = s.includes("'") && !s.includes('"') ? '"' : "'";
  let out = "";
  for (const ch of s) {
    const c = ch.codePointAt(0);
    if (ch === "\\") out += "\\\\";
    else if (ch === q) out += `\\${q}`;
    else if (ch === "\n") out += "\\n";
    else if (ch === "\r") out += "\\r";
    else if (ch === "\t") out += "\\t";
    else if (c < 0x20 || c === 0x7f) out += `\\x${c.toString(16).padStart(2, "0")}`;
    else if (c >= 0x80 && c < 0xa0) out += `\\x${c.toString(16).padStart(2, "0")}`;
    else if (c === 0xad) out += "\\xad";
    else if (
      /\p{Cc}|\p{Cf}|\p{Cs}|\p{Co}|\p{Cn}|\p{Zl}|\p{Zp}/u.test(ch) ||
      (/\p{Zs}/u.test(ch) && ch !== " ")
    ) {
      out += c > 0xffff ? `\\U${c.toString(16).padStart(8, "0")}` : `\\u${c.toString(16).padStart(4, "0")}`;
    } else out += ch;
  }
  return `${q}${out}${q}`;
}

/** Python's repr of a value as the app's messages write it (`{value!r}`). */
export function repr(v) {
  if (typeof v === "string") return reprStr(v);
  if (typeof v === "number") return reprFloat(v);
  if (typeof v === "boolean") return v ? "True" : "False";
  if (v === null || v === undefined) return "None";
  return String(v);
}

/** Python's float(text) for a str: ``null`` where Python raises ValueError. */
export function parseFloatPy(text) {
  // Python strips what str.isspace() calls white space (the file separators U+001C..U+001F too)
  const ws = (c) => /\s/.test(c) || (c >= "\u001c" && c <= "\u001f");
  let lo = 0;
  let hi = text.length;
  while (lo < hi && ws(text[lo])) lo++;
  while (hi > lo && ws(text[hi - 1])) hi--;
  const s = text.slice(lo, hi);
  const num = /^[+-]?(?:(?:\d(?:_?\d)*)(?:\.(?:\d(?:_?\d)*)?)?|\.\d(?:_?\d)*)(?:[eE][+-]?\d(?:_?\d)*)?$/;
  if (num.test(s)) return Number(s.replace(/_/g, ""));
  const m = /^([+-]?)(inf|infinity|nan)$/i.exec(s);
  if (m) return m[2].toLowerCase() === "nan" ? Number.NaN : m[1] === "-" ? -Infinity : Infinity;
  return null;
}

/** numpy.degrees: x * (180 / pi) with the constant rounded once. */
export const DEG = 180 / Math.PI;
