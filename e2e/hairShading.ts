// The hair shaders' formulas on the CPU, for checking what the GPU drew.

export type V3 = [number, number, number];

// The shaders' integer hash (hair_hash.glsl), for predicting per-strand variation.
function mix32(x: number): number {
  x = (x ^ (x >>> 16)) >>> 0;
  x = Math.imul(x, 0x7feb352d) >>> 0;
  x = (x ^ (x >>> 15)) >>> 0;
  x = Math.imul(x, 0x846ca68b) >>> 0;
  return (x ^ (x >>> 16)) >>> 0;
}
export const hash = (x: number): number => (mix32(x) >>> 8) / 16777216;

export const norm = (v: V3): V3 => {
  const l = Math.hypot(...v);
  return [v[0] / l, v[1] / l, v[2] / l];
};
export const dot = (a: V3, b: V3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const srgbToLinear = (c: number): number => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4);

/** Kajiya-Kay as the shader computes it (hair_kajiya_kay.glsl). */
export function kajiyaKay(T: V3, N: V3, L: V3, E: V3, colour: V3, shift: number, jitter: number): V3 {
  const specular = (s: number, exponent: number): number => {
    const t = norm([T[0] + s * N[0], T[1] + s * N[1], T[2] + s * N[2]]);
    const tl = dot(t, L);
    const te = dot(t, E);
    return Math.max(0, Math.sqrt(Math.max(0, 1 - tl * tl)) * Math.sqrt(Math.max(0, 1 - te * te)) - tl * te) ** exponent;
  };
  const tl = dot(T, L);
  const diffuse = Math.sqrt(Math.max(0, 1 - tl * tl));
  const primary = specular(shift - 0.05, 80) * 0.12;
  const secondary = specular(shift + 0.1, 24) * 0.25 * (0.6 + 0.8 * jitter);
  return colour.map((c) => c * diffuse * 0.75 + primary + c * secondary) as V3;
}

const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));
const gaussian = (width: number, x: number): number => Math.exp((-0.5 * x * x) / (width * width)) / (Math.sqrt(2 * Math.PI) * width);
const fresnel = (cosTheta: number): number => {
  const f0 = ((1 - 1.55) / (1 + 1.55)) ** 2;
  return f0 + (1 - f0) * (1 - cosTheta) ** 5;
};

/** The Marschner lobes as the shader computes them (hair_marschner.glsl), written out from Karis (2016). */
export function marschner(T: V3, L: V3, E: V3, colour: V3, roughness: number, shift: number): V3 {
  const sinL = clamp(dot(T, L), -1, 1);
  const sinE = clamp(dot(T, E), -1, 1);
  const cosThetaD = Math.cos(0.5 * Math.abs(Math.asin(sinE) - Math.asin(sinL)));
  const lp = L.map((l, i) => l - sinL * T[i]!) as V3;
  const ep = E.map((e, i) => e - sinE * T[i]!) as V3;
  const cosPhi = dot(lp, ep) / Math.sqrt(dot(lp, lp) * dot(ep, ep) + 1e-4);
  const cosHalfPhi = Math.sqrt(clamp(0.5 + 0.5 * cosPhi, 0, 1));
  const etaPrime = 1.19 / cosThetaD + 0.36 * cosThetaD;
  const b = roughness * roughness;
  const s = 0.035 + shift;
  const thetaH = sinL + sinE;
  const aR = -2 * s;
  const rShift = 2 * Math.sin(aR) * (Math.cos(aR) * cosHalfPhi * Math.sqrt(Math.max(0, 1 - sinE * sinE)) + Math.sin(aR) * sinE);
  const r = gaussian(b * Math.SQRT2 * Math.max(cosHalfPhi, 0.05), thetaH - rShift) * 0.25 * cosHalfPhi * fresnel(Math.sqrt(clamp(0.5 + 0.5 * dot(L, E), 0, 1)));
  const a = 1 / etaPrime;
  const h = cosHalfPhi * (1 + a * (0.6 - 0.8 * cosPhi));
  const fTT = fresnel(cosThetaD * Math.sqrt(clamp(1 - h * h, 0, 1)));
  const tt = gaussian(0.5 * b, thetaH - s) * Math.exp(-3.65 * cosPhi - 3.98) * (1 - fTT) ** 2;
  const fTRT = fresnel(cosThetaD * 0.5);
  const trt = gaussian(2 * b, thetaH - 4 * s) * Math.exp(17 * cosPhi - 16.78) * (1 - fTRT) ** 2 * fTRT;
  const n = norm(ep.map((v, i) => v + 1e-5 * E[i]!) as V3);
  const wrapped = clamp((dot(n, L) + 1) / 4, 0, 0.5);
  return colour.map((c) => {
    const absorbTT = c ** ((0.5 * Math.sqrt(Math.max(0, 1 - h * h * a * a))) / cosThetaD);
    const absorbTRT = c ** (0.8 / cosThetaD);
    return r + tt * absorbTT + trt * absorbTRT + c * wrapped * 1.5;
  }) as V3;
}
