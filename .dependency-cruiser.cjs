/**
 * The layers of src/, bottom to top. A folder may import its own layer's files and any layer below
 * it; never one above, and never a sibling renderer or a sibling UI folder (they meet in app/ or
 * main.ts). `npm run layers` checks it; docs/architecture.md explains each layer.
 */
const LAYERS = [
  ['shaders'],
  ['noise'],
  ['model'],
  ['gpu'],
  ['planet', 'cloud', 'noise-view'],
  ['app'],
  ['panel'],
  ['custom', 'analysis', 'exports'],
];

const folder = (names) => `^src/(${names.join('|')})/`;

const upward = LAYERS.slice(0, -1).map((layer, i) => ({
  name: `no-upward-from-${layer.join('-')}`,
  comment: `${layer.join(', ')} may import only the layers below: ${LAYERS.slice(0, i).flat().join(', ') || 'none'}.`,
  severity: 'error',
  from: { path: folder(layer) },
  to: { path: folder(LAYERS.slice(i + 1).flat()) },
}));

const siblings = LAYERS.filter((layer) => layer.length > 1).flatMap((layer) =>
  layer.map((name) => ({
    name: `no-sibling-from-${name}`,
    comment: `${name} does not import its siblings (${layer.filter((n) => n !== name).join(', ')}): what they share lives below.`,
    severity: 'error',
    from: { path: folder([name]) },
    to: { path: folder(layer.filter((n) => n !== name)) },
  })),
);

module.exports = {
  forbidden: [
    ...upward,
    ...siblings,
    {
      name: 'no-main-import',
      comment: 'src/main.ts is the entry: nothing imports it.',
      severity: 'error',
      from: {},
      to: { path: '^src/main\\.ts$' },
    },
    {
      name: 'no-unlayered-folder',
      comment: 'Every folder of src/ is in a layer: add a new one to LAYERS.',
      severity: 'error',
      from: { path: '^src/', pathNot: [folder(LAYERS.flat()), '^src/[^/]+$'] },
      to: {},
    },
    { name: 'no-circular', severity: 'error', from: {}, to: { circular: true } },
    {
      name: 'no-unresolvable',
      comment: "An import that resolves to nothing (lil-gui's stylesheet resolves through vite.config.ts's alias).",
      severity: 'error',
      from: {},
      to: { couldNotResolve: true, pathNot: '^lil-gui/dist/lil-gui\\.css$' },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    exclude: { path: '^src/.*\\.d\\.ts$' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
    enhancedResolveOptions: {
      exportsFields: ['exports'],
      conditionNames: ['import', 'require', 'node', 'default', 'types'],
    },
  },
};
