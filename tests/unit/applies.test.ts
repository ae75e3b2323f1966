import { describe, expect, it } from 'vitest';
import { applies, inertReason, type Capabilities } from '../../src/panel/applies';
import { SCHEMA, defaults, type Params } from '../../src/model/params';

const can: Capabilities = { floatTargets: true, storeSlice: true, frozenTime: false };
const shown = (p: Params, c = can): string[] => SCHEMA.filter((s) => applies(s.path, p, c)).map((s) => s.path);
const withValues = (values: Record<string, string | number | boolean>): Params => {
  const p = defaults();
  for (const [path, v] of Object.entries(values)) {
    const [g, k] = path.split('.') as [keyof Params, string];
    p[g][k] = v;
  }
  return p;
};

describe('which controls apply', () => {
  it("at the defaults: the scene's controls, none of another basis's, none of the noise view's slice", () => {
    const paths = shown(defaults());
    for (const hidden of [
      'planet.interpolation',
      'planet.worleyReturn',
      'planet.jitter',
      'planet.gaborFrequency',
      'planet.orientation',
      'cloud.distance',
      'cloud.impulses',
      'explorer.x',
      'explorer.texels',
      'export.tile',
    ])
      expect(paths, hidden).not.toContain(hidden);
    for (const visible of [
      'planet.octaves',
      'planet.period',
      'planet.seaLevel',
      'cloud.noiseSource',
      'cloud.temporal',
      'light.azimuth',
      'animation.speed',
      'view.wireframe',
      'export.size',
    ])
      expect(paths, visible).toContain(visible);
  });

  it('a basis brings its own options, and only they come and go with it', () => {
    const base = new Set(shown(defaults()));
    const diff = (values: Record<string, string>): string[] =>
      shown(withValues(values))
        .filter((p) => !base.has(p))
        .concat([...base].filter((p) => !shown(withValues(values)).includes(p)).map((p) => `-${p}`));
    expect(diff({ 'planet.basis': 'value' })).toEqual(['planet.interpolation']);
    expect(diff({ 'planet.basis': 'worley' })).toEqual(['planet.worleyReturn', 'planet.distance', 'planet.jitter']);
    expect(diff({ 'planet.basis': 'gabor' })).toEqual([
      'planet.gaborDirections',
      'planet.gaborFrequency',
      'planet.bandwidth',
      'planet.impulses',
    ]);
    expect(diff({ 'planet.basis': 'gabor', 'planet.gaborDirections': 'anisotropic' })).toContain('planet.orientation');
    // Simplex cannot tile; the cloud cannot bake it (nor Gabor, which it always bakes).
    expect(diff({ 'planet.basis': 'simplex' })).toEqual(['-planet.period']);
    expect(diff({ 'cloud.basis': 'simplex' })).toEqual(['-cloud.noiseSource', '-cloud.period']);
    expect(diff({ 'cloud.basis': 'gabor' })).toEqual([
      'cloud.gaborDirections',
      'cloud.gaborFrequency',
      'cloud.bandwidth',
      'cloud.impulses',
      '-cloud.noiseSource',
    ]);
  });

  it("Compare with shows only for the difference layer of its own object's noise view, and brings the options of what it compares with", () => {
    const difference = { 'view.mode': 'noise', 'explorer.layer': 'difference' };
    expect(shown(withValues(difference))).toContain('planet.compare');
    expect(shown(withValues(difference))).not.toContain('cloud.compare');
    expect(shown(withValues({ ...difference, 'explorer.source': 'cloud' }))).toContain('cloud.compare');
    expect(shown(withValues({ ...difference, 'explorer.source': 'cloud' }))).not.toContain('planet.compare');
    // Another layer, or the scene: nothing is compared.
    expect(shown(withValues({ 'view.mode': 'noise', 'explorer.layer': 'noise' }))).not.toContain('planet.compare');
    expect(shown(withValues({ 'explorer.layer': 'difference' }))).not.toContain('planet.compare');
    expect(shown(defaults())).not.toContain('planet.compare');
    // Compared with value noise its Interpolation applies, with Worley its cells' controls; not otherwise.
    const custom = { ...difference, 'planet.basis': 'custom' };
    expect(shown(withValues({ ...custom, 'planet.compare': 'value' }))).toContain('planet.interpolation');
    expect(shown(withValues({ ...custom, 'planet.compare': 'worley' }))).toEqual(
      expect.arrayContaining(['planet.worleyReturn', 'planet.distance', 'planet.jitter']),
    );
    expect(shown(withValues({ ...custom, 'planet.compare': 'perlin' }))).not.toContain('planet.interpolation');
    expect(shown(withValues({ ...custom, 'planet.compare': 'perlin' }))).not.toContain('planet.worleyReturn');
    expect(shown(withValues({ ...custom, 'planet.compare': 'value', 'explorer.layer': 'noise' }))).not.toContain(
      'planet.interpolation',
    );
  });

  it("the custom basis's noise is baked only where its Period says it repeats: Noise source shows with a Period, not without", () => {
    expect(shown(withValues({ 'cloud.basis': 'custom', 'cloud.period': 0 }))).not.toContain('cloud.noiseSource');
    expect(shown(withValues({ 'cloud.basis': 'custom', 'cloud.period': 4 }))).toContain('cloud.noiseSource');
    // A built-in lattice basis is baked with or without one.
    expect(shown(withValues({ 'cloud.basis': 'perlin', 'cloud.period': 0 }))).toContain('cloud.noiseSource');
    expect(
      shown(withValues({ 'cloud.basis': 'custom', 'cloud.period': 4 }), { ...can, floatTargets: false }),
    ).not.toContain('cloud.noiseSource');
  });

  it("the layer's radii and climate bands come with the layer: a box has none", () => {
    expect(shown(defaults())).not.toContain('cloud.layerBase');
    expect(shown(defaults())).not.toContain('cloud.layerTop');
    expect(shown(defaults())).not.toContain('cloud.bands');
    const layer = shown(withValues({ 'cloud.shape': 'layer' }));
    expect(layer.filter((p) => !shown(defaults()).includes(p))).toEqual([
      'cloud.layerBase',
      'cloud.layerTop',
      'cloud.bands',
    ]);
    expect(shown(withValues({ 'cloud.shape': 'layer', 'cloud.enabled': false }))).not.toContain('cloud.layerBase');
  });

  it('Reference marches computed noise, fully: Noise source, Temporal reuse and its cycle go', () => {
    const paths = shown(withValues({ 'cloud.quality': 'reference' }));
    expect(paths).not.toContain('cloud.noiseSource');
    expect(paths).not.toContain('cloud.temporal');
    expect(paths).not.toContain('cloud.cycle');
    expect(paths).toContain('cloud.density');
  });

  it('the reuse cycle comes with temporal reuse, and rests while the link holds time as the reuse does', () => {
    expect(shown(defaults())).toContain('cloud.cycle');
    expect(shown(withValues({ 'cloud.temporal': false }))).not.toContain('cloud.cycle');
    expect(shown(defaults(), { floatTargets: false, storeSlice: false, frozenTime: false })).not.toContain(
      'cloud.cycle',
    );
    expect(inertReason('cloud.cycle', { floatTargets: true, storeSlice: true, frozenTime: true })).toMatch(/\?t=/);
  });

  it('a planet turned off keeps only its switch, and the view of its triangles and spin go with it', () => {
    const paths = shown(withValues({ 'planet.enabled': false }));
    expect(paths.filter((p) => p.startsWith('planet.'))).toEqual(['planet.enabled']);
    expect(paths).not.toContain('view.wireframe');
    expect(paths).not.toContain('view.autoRotate');
    expect(paths).toContain('view.stats');
  });

  it('in the noise view of the planet nothing moves with time, and Texels only count while the slice is stored', () => {
    const planet = shown(withValues({ 'view.mode': 'noise', 'planet.period': 4 }));
    expect(planet.filter((p) => p.startsWith('animation.'))).toEqual([]);
    expect(planet).toContain('explorer.storage');
    expect(planet).not.toContain('explorer.texels');
    expect(planet).not.toContain('planet.amplitude');
    expect(shown(withValues({ 'view.mode': 'noise', 'explorer.colormap': 'palette' }))).not.toContain(
      'planet.amplitude',
    );
  });

  it('the machine decides the bake, the history and the stored slice', () => {
    const none = { floatTargets: false, storeSlice: false, frozenTime: false };
    expect(shown(defaults(), none)).not.toContain('cloud.noiseSource');
    expect(shown(defaults(), none)).not.toContain('cloud.temporal');
    const noise = withValues({ 'view.mode': 'noise', 'explorer.storage': 'baked', 'planet.period': 4 });
    expect(shown(noise)).toContain('explorer.texels');
    expect(shown(noise, none)).not.toContain('explorer.storage');
    // The slice is stored over one period: without one, Storage goes.
    expect(shown(withValues({ 'view.mode': 'noise', 'explorer.storage': 'baked' }))).not.toContain('explorer.storage');
  });

  it("an object turned off keeps its switch; the noise view keeps its source's noise and the palette it asks for", () => {
    const off = shown(withValues({ 'cloud.enabled': false }));
    expect(off.filter((p) => p.startsWith('cloud.'))).toEqual(['cloud.enabled']);
    const slice = shown(withValues({ 'view.mode': 'noise', 'explorer.source': 'cloud' }));
    expect(slice.filter((p) => p.startsWith('planet.'))).toEqual([]);
    expect(slice).toContain('cloud.octaves');
    expect(slice).not.toContain('cloud.density');
    expect(slice).not.toContain('light.azimuth');
    expect(slice).toContain('animation.speed');
    const coloured = shown(withValues({ 'view.mode': 'noise', 'explorer.colormap': 'palette' }));
    expect(coloured).toContain('planet.palette');
    expect(coloured).toContain('planet.seaLevel');
    expect(shown(withValues({ 'planet.palette': 'lunar' }))).not.toContain('planet.seaLevel');
    expect(shown(withValues({ 'planet.period': 4 }))).toContain('export.tile');
    // A tile is one period of the slice: the unrolled sphere has none.
    expect(shown(withValues({ 'planet.period': 4, 'explorer.surface': 'sphere' }))).not.toContain('export.tile');
    // What has nothing to act on goes: the next octave's weight with one octave, the erosion's scale without erosion.
    expect(shown(withValues({ 'planet.octaves': 1 }))).not.toContain('planet.persistence');
    expect(shown(withValues({ 'planet.octaves': 1 }))).not.toContain('planet.lacunarity');
    expect(shown(withValues({ 'cloud.erosion': 0 }))).not.toContain('cloud.erosionFrequency');
  });

  it("says why time's controls do nothing while the link holds time, and only then", () => {
    const frozen = { ...can, frozenTime: true };
    expect(inertReason('animation.speed', frozen)).toMatch(/\?t=/);
    expect(inertReason('cloud.temporal', frozen)).toMatch(/\?t=/);
    expect(inertReason('view.autoRotate', frozen)).toMatch(/\?t=/);
    expect(inertReason('animation.speed', can)).toBe('');
    expect(inertReason('animation.paused', frozen)).toMatch(/\?t=/);
    for (const live of ['planet.octaves', 'light.azimuth', 'animation.loop', 'view.mode'])
      expect(inertReason(live, frozen), live).toBe('');
  });

  it("the unrolled sphere has no depth, no lattice lines and nothing stored: the plane's rows go with it", () => {
    const plane = withValues({ 'view.mode': 'noise', 'planet.period': 4, 'explorer.storage': 'baked' });
    const sphere = withValues({
      'view.mode': 'noise',
      'planet.period': 4,
      'explorer.storage': 'baked',
      'explorer.surface': 'sphere',
    });
    const explorer = (p: Params) => shown(p).filter((k) => k.startsWith('explorer.'));
    const gone = explorer(plane).filter((k) => !explorer(sphere).includes(k));
    expect(gone).toEqual(['explorer.z', 'explorer.lattice', 'explorer.storage', 'explorer.texels']);
    expect(explorer(sphere)).toEqual(expect.arrayContaining(['explorer.source', 'explorer.layer', 'explorer.x']));
    // Stored procedurally, it has no texels to count; on a machine that cannot store, neither.
    expect(explorer(withValues({ 'view.mode': 'noise', 'planet.period': 4 }))).not.toContain('explorer.texels');
    expect(explorer(withValues({ 'view.mode': 'noise', 'planet.period': 4 }))).toContain('explorer.z');
    expect(shown(plane, { ...can, storeSlice: false })).not.toContain('explorer.texels');
  });

  it("the planet's own rows stay with any palette but the sea's, and the cloud's erosion scale comes with erosion", () => {
    const lunar = shown(withValues({ 'planet.palette': 'lunar' }));
    const terrain = shown(defaults());
    expect(terrain.filter((p) => p.startsWith('planet.') && !lunar.includes(p))).toEqual(['planet.seaLevel']);
    expect(shown(withValues({ 'cloud.erosion': 0.2 }))).toContain('cloud.erosionFrequency');
    expect(shown(withValues({ 'planet.octaves': 2 }))).toEqual(
      expect.arrayContaining(['planet.persistence', 'planet.lacunarity']),
    );
    expect(shown(withValues({ 'planet.basis': 'gabor', 'planet.gaborDirections': 'isotropic' }))).not.toContain(
      'planet.orientation',
    );
    expect(shown(withValues({ 'planet.basis': 'perlin', 'planet.gaborDirections': 'anisotropic' }))).not.toContain(
      'planet.orientation',
    );
    // The code is the custom basis's own, edited in the editor.
    expect(shown(withValues({ 'planet.basis': 'custom' }))).toContain('planet.code');
    expect(shown(defaults())).not.toContain('planet.code');
  });
});
