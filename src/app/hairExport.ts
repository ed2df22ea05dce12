import { Color } from 'three';
import { generatedHairStrands } from '../io/groom/styleToHair';
import { writeHair } from '../io/groom/writeHair';
import type { HairStyle } from '../model/HairStyle';

/**
 * A style's generated strands (each wisp's points as drawn, metres) as a
 * `.hair` file: thickness tapering as drawn, the hair colour per point.
 * Loaded when the first export is made. Throws a GroomError when the
 * strands do not fit the format.
 */
export function styleHairFile(style: HairStyle, wisps: readonly Float32Array[], tipFraction: number): Uint8Array {
  const colour = new Color(style.hair.colour);
  const rgb: [number, number, number] = [colour.r, colour.g, colour.b];
  const strands = generatedHairStrands(wisps, style.hair.pointsPerStrand, { strandWidth: style.hair.strandWidth, tipFraction, colour: rgb });
  return writeHair(strands, { text: `Hair Studio: ${style.name || 'Untitled'} (metres)`, defaultThickness: style.hair.strandWidth, defaultColour: rgb });
}
