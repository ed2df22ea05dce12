import type { Distribution, HairStyle } from '../model/HairStyle';
import { setWispParams } from '../model/ops';
import type { CameraViewName } from '../render/cameraViews';
import type { ToolbarItem } from '../ui/Toolbar';

/** What the view's commands act on. */
export interface ViewTargets {
  style(): HairStyle;
  /** Applies an edit as one undo step. */
  apply(label: string, edit: (style: HairStyle) => HairStyle): void;
  scalpTinted(): boolean;
  setScalpTint(on: boolean): void;
  hairShown(): boolean;
  setHairShown(on: boolean): void;
  setView(name: CameraViewName): void;
}

/** The offset distribution every wisp uses, or 'mixed'. */
export function distributionOf(style: HairStyle): Distribution | 'mixed' {
  const kinds = new Set(style.wisps.map((w) => w.params.distribution));
  return kinds.size === 1 ? [...kinds][0]! : kinds.size === 0 ? 'linear-offset' : 'mixed';
}

/** The top bar's commands after the file commands: offsets, scalp tint, hair shown, the named views. */
export function viewCommands(t: ViewTargets): ToolbarItem[] {
  return [
    'separator',
    {
      kind: 'choice',
      id: 'distribution',
      label: 'Offsets',
      title: "How member strands spread around each wisp's key strand: the paper's offsets keep a wisp's shape, Choe & Ko's make curved wisps wavy",
      options: () => [
        ...(distributionOf(t.style()) === 'mixed' ? [{ value: 'mixed', label: 'Mixed' }] : []),
        { value: 'linear-offset', label: 'Linear (paper)' },
        { value: 'choe-ko', label: 'Choe & Ko' },
      ],
      value: () => distributionOf(t.style()),
      choose: (value) => {
        if (value !== 'linear-offset' && value !== 'choe-ko') return;
        t.apply('Offset distribution', (style) => style.wisps.reduce((s, wisp) => setWispParams(s, { wispId: wisp.id, params: { distribution: value } }), style));
      },
    },
    'separator',
    { id: 'scalp', label: 'Tint', title: 'Tint the scalp: where hair can grow, the wisps\' triangles marked green, so bare scalp shows in the tint', key: 't', run: () => t.setScalpTint(!t.scalpTinted()), pressed: () => t.scalpTinted() },
    { id: 'hair', label: 'Hair', title: 'Show or hide the hair', key: 'h', run: () => t.setHairShown(!t.hairShown()), pressed: () => t.hairShown() },
    'separator',
    { id: 'view-front', label: 'Front', title: 'View the head from the front', key: '1', run: () => t.setView('front') },
    { id: 'view-side', label: 'Side', title: 'View the head from its left side', key: '3', run: () => t.setView('side') },
    { id: 'view-back', label: 'Back', title: 'View the head from behind', key: '9', run: () => t.setView('back') },
    { id: 'view-top', label: 'Top', title: 'View the head from above', key: '7', run: () => t.setView('top') },
  ];
}
