// The twins: the app's float64 noise (src/noise), as it stands.
export * from '../../../src/noise/index';
