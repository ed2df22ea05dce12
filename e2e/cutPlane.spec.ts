import { expect, test, type Page } from '@playwright/test';
import { doc, drag, editorState, press } from './editing';
import { idle, openStudio } from './studio';

/** The lowest point of a wisp's strands as drawn, m. */
async function lowest(page: Page, wispId: string): Promise<number> {
  return page.evaluate((id) => {
    const positions = window.__hair!.wispPositions(id)!;
    let y = Infinity;
    for (let i = 1; i < positions.length; i += 3) y = Math.min(y, positions[i]!);
    return y;
  }, wispId);
}

const gizmo = (page: Page) => page.evaluate(() => window.__hair!.editor.cutPlane());

test.describe('the cut-plane gizmo', () => {
  test('placing a cut plane, then dragging its handle up with the mouse, shortens the wisp below it in one undo step', async ({ page }) => {
    const { errors } = await openStudio(page, '/?style=empty');
    // One long straight wisp that hangs from above the ear to below the jaw, seen from the right.
    const problem = await page.evaluate(async () => {
      const style = await (await fetch('styles/long-straight.json')).json();
      style.wisps = style.wisps.filter((w: { id: string }) => w.id === 'w99');
      style.hair.densityScale = 0.3;
      return window.__hair!.openStyle(style);
    });
    expect(problem).toBeNull();
    await idle(page);
    // A little from above, the wisp right of the middle: the handles clear of the panels on the left.
    await page.evaluate(() => window.__hair!.render.setCamera([0.9, 0.02, 0.01], [0.07, -0.12, 0.01]));
    await idle(page);
    const [wispId] = (await doc(page)).wisps.map((w) => w.id);
    const uncut = await lowest(page, wispId!);

    await press(page, 'Control+a');
    expect(await gizmo(page)).toBeNull();
    // Cut plane (P): a cut in plane mode, level, 2/3 of the way down the wisp; the gizmo shows.
    await press(page, 'p');
    const wisp = (await doc(page)).wisps[0]!;
    const cut = wisp.modifiers.at(-1)!;
    expect(cut).toMatchObject({ type: 'cut', mode: 'plane', plane: { normal: [0, -1, 0] } });
    const placed = await gizmo(page);
    expect(placed).not.toBeNull();
    const rootY = wisp.keyStrand[0]![1];
    expect(placed!.origin[1]).toBeLessThan(rootY - 0.55 * (rootY - uncut));
    expect(placed!.origin[1]).toBeGreaterThan(rootY - 0.75 * (rootY - uncut));
    expect(await lowest(page, wispId!)).toBeGreaterThan(placed!.origin[1] - 0.002);
    const steps = (await page.evaluate(() => window.__hair!.documents.steps())).undo;

    // Drag the move handle 60 px up the screen: the plane rises along its normal, the strands end higher.
    await drag(page, placed!.centre, { x: placed!.centre.x, y: placed!.centre.y - 60 }, 6);
    const moved = await gizmo(page);
    expect(moved!.normal).toEqual([0, -1, 0]);
    expect(moved!.origin[1]).toBeGreaterThan(placed!.origin[1] + 0.04);
    const cutHigher = await lowest(page, wispId!);
    expect(cutHigher).toBeGreaterThan(placed!.origin[1] + 0.03);
    expect(cutHigher).toBeGreaterThan(moved!.origin[1] - 0.002);
    expect((await page.evaluate(() => window.__hair!.documents.steps())).undo).toBe(steps + 1);
    expect((await editorState(page)).wisps).toEqual([wispId]);

    // An orange handle tilts it about its centre (seen from the side, the one on the edge across the view).
    const edge = moved!.edges.reduce((a, b) => (Math.abs(b.x - moved!.centre.x) > Math.abs(a.x - moved!.centre.x) ? b : a));
    expect(Math.abs(edge.x - moved!.centre.x)).toBeGreaterThan(20);
    await drag(page, edge, { x: edge.x, y: edge.y - 25 }, 5);
    const tilted = await gizmo(page);
    expect(Math.abs(tilted!.normal[0]) + Math.abs(tilted!.normal[2])).toBeGreaterThan(0.1);
    expect((await page.evaluate(() => window.__hair!.documents.steps())).undo).toBe(steps + 2);

    // Each drag is one step back.
    await press(page, 'Control+z');
    await press(page, 'Control+z');
    expect((await gizmo(page))!.origin).toEqual(placed!.origin);
    expect(await lowest(page, wispId!)).toBeLessThan(placed!.origin[1] + 0.002);
    expect(await page.evaluate(() => window.__hair!.glError())).toBe(0);
    expect(errors).toEqual([]);
  });
});
