package io.github.imusteadicam.core.warp;

/** How a warped sub-pixel position becomes a pixel address. */
public enum Rounding {
    /** To the nearest pixel (floor(x + 0.5)): no mean bias. */
    NEAREST,
    /** Toward zero, as a Java (int) cast and jAER's Steadicam do: a bias of about -0.5 px. For comparison only. */
    TRUNCATE
}
