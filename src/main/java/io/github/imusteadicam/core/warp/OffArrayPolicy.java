package io.github.imusteadicam.core.warp;

/** What happens to an event whose stabilized position falls outside the pixel array. */
public enum OffArrayPolicy {
    /** Remove it from the output (the batch is compacted); counted. */
    DROP,
    /** Keep it in place with its warped coordinates and {@code EventBatch.FLAG_OFF_ARRAY} set; counted. */
    FLAG
}
