package io.github.imusteadicam.jaer;

import io.github.imusteadicam.core.imu.AxisMapping;

/**
 * The core's axis presets as an enum, so that jAER shows them in a combo box. The filter feeds the
 * core jAER's IMUSample getters (tilt, pan, roll); {@link #JAER_IMUSAMPLE} is right for them.
 */
public enum AxisPreset {
    JAER_IMUSAMPLE(AxisMapping.JAER_IMUSAMPLE),
    IDENTITY(AxisMapping.IDENTITY),
    DAVIS_RAW(AxisMapping.DAVIS_RAW),
    DV_AEDAT4(AxisMapping.DV_AEDAT4);

    private final AxisMapping mapping;

    AxisPreset(AxisMapping mapping) {
        this.mapping = mapping;
    }

    public AxisMapping mapping() {
        return mapping;
    }
}
