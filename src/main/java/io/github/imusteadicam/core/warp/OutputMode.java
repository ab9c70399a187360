package io.github.imusteadicam.core.warp;

/**
 * What a warp does with an event whose stabilized position falls off the pixel array. Every caller
 * names one: the core has no default, since each edge has its own reason.
 */
public enum OutputMode {
    /** Remove it from the batch (the batch is compacted); counted. */
    DROP,
    /** Keep it in place with its warped coordinates and {@code EventBatch.FLAG_OFF_ARRAY} set; counted. */
    FLAG,
    /**
     * Keep it in place with its warped coordinates, flags untouched; counted. For consumers that test
     * the coordinates themselves ({@link io.github.imusteadicam.core.camera.PixelArray#offArray}), as
     * the file writers do.
     */
    COUNT_ONLY
}
