/**
 * Stabilization quality metrics over primitive event arrays: residual against ground truth
 * ({@link io.github.imusteadicam.metrics.ResidualStats}), Gaussian-splat sharpness S_G
 * ({@link io.github.imusteadicam.metrics.GaussianSharpness}, the quality measure), nearest-pixel
 * sharpness S ({@link io.github.imusteadicam.metrics.NearestPixelSharpness}, for comparison with the
 * literature only), and the off-array fraction, bundled in {@link io.github.imusteadicam.metrics.QualityReport}.
 * No I/O; definitions and pitfalls in docs/metrics.md.
 */
package io.github.imusteadicam.metrics;
