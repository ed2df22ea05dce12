import { ConeGeometry, CylinderGeometry, Group, Mesh, MeshBasicMaterial, type ColorRepresentation, type LineBasicMaterial } from 'three';

/** Drawn after the hair, over everything: handles must stay visible and pickable behind hair. */
export const OVERLAY_ORDER = 100;

/** A handle's material: drawn over everything, never hidden by depth, never tone-mapped. */
export function overlayMaterial<T extends MeshBasicMaterial | LineBasicMaterial>(material: T): T {
  material.depthTest = false;
  material.depthWrite = false;
  material.transparent = true;
  material.toneMapped = false;
  return material;
}

/**
 * A key strand's or control point's material where the head does not hide
 * it: tested against the head's depth (the hair writes none, so handles stay
 * in sight behind hair, as before).
 */
export function inSightMaterial<T extends MeshBasicMaterial | LineBasicMaterial>(material: T): T {
  overlayMaterial(material);
  material.depthTest = true;
  return material;
}

/** How much of a hidden handle shows through the head: enough to find it, too little to read as over the face. */
export const BEHIND_HEAD_OPACITY = 0.22;

/** Its faint twin, drawn whatever is in front: where the head hides the handle, this is what shows. */
export function behindHeadMaterial<T extends MeshBasicMaterial | LineBasicMaterial>(material: T): T {
  overlayMaterial(material);
  material.opacity = BEHIND_HEAD_OPACITY;
  return material;
}

/** An arrow along +y of unit length: a shaft and a cone, scaled and turned into place. */
export function overlayArrow(colour: ColorRepresentation): Group {
  const group = new Group();
  const material = overlayMaterial(new MeshBasicMaterial({ color: colour }));
  const shaft = new Mesh(new CylinderGeometry(0.035, 0.035, 0.78, 8), material);
  shaft.position.y = 0.39;
  const head = new Mesh(new ConeGeometry(0.1, 0.22, 12), material);
  head.position.y = 0.89;
  group.add(shaft, head);
  for (const m of [shaft, head]) m.renderOrder = OVERLAY_ORDER + 2;
  return group;
}
