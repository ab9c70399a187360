package io.github.imusteadicam.jaer;

import io.github.imusteadicam.core.Stabilizer;
import io.github.imusteadicam.core.StabilizerConfig;
import io.github.imusteadicam.core.camera.CameraGeometry;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.function.Consumer;
import java.util.function.Supplier;
import net.sf.jaer.chip.AEChip;

/**
 * Keeps the filter's {@link PacketStabilizer} in step with its settings: builds it, reconfigures it when
 * a setting, the calibration or the chip's size changed, and runs the commands the GUI queued. The
 * engine is touched only on the filtering thread; the other threads mark changes and queue commands.
 */
final class EngineControl {
    private final Supplier<SteadicamSettings> settings;
    private final FilterCalibration calibration;
    private final ConcurrentLinkedQueue<Consumer<PacketStabilizer>> commands = new ConcurrentLinkedQueue<>();
    private volatile boolean coreDirty = true;
    private volatile boolean policyDirty = true;

    // filtering thread only
    private PacketStabilizer engine;
    private int widthPx;
    private int heightPx;

    EngineControl(Supplier<SteadicamSettings> settings, FilterCalibration calibration) {
        this.settings = settings;
        this.calibration = calibration;
    }

    /** The stabilizer's configuration changed (any thread): rebuilt at the next packet. */
    void coreChanged() {
        coreDirty = true;
    }

    /** A packet policy (off-array, late events) changed (any thread): in force from the next packet. */
    void policyChanged() {
        policyDirty = true;
    }

    /** Runs {@code command} on the filtering thread at the start of the next packet (any thread). */
    void queue(Consumer<PacketStabilizer> command) {
        commands.add(command);
    }

    /** Builds or reconfigures the engine and runs the queued commands; null when the chip has no size yet. */
    PacketStabilizer prepare(AEChip chip) {
        int w = chip.getSizeX();
        int h = chip.getSizeY();
        if (w <= 0 || h <= 0) {
            return null;
        }
        configure(chip, w, h);
        Consumer<PacketStabilizer> c;
        while ((c = commands.poll()) != null) {
            c.accept(engine);
        }
        configure(chip, w, h); // a command may have changed the configuration: in force from this packet on
        return engine;
    }

    /** The engine (filtering thread), null before the first packet and after {@link #drop}. */
    PacketStabilizer engine() {
        return engine;
    }

    /** Forgets the engine after a fault: the next packet builds a new one with the stored gyro bias. */
    void drop() {
        engine = null;
    }

    int widthPx() {
        return widthPx;
    }

    int heightPx() {
        return heightPx;
    }

    private void configure(AEChip chip, int w, int h) {
        boolean calibrationChanged = calibration.takeChanged();
        if (engine == null || coreDirty || calibrationChanged || w != widthPx || h != heightPx) {
            coreDirty = false;
            SteadicamSettings s = settings.get();
            CameraGeometry camera = s.camera(w, h, pitchUm(chip.getPixelWidthUm()), pitchUm(chip.getPixelHeightUm()));
            double[] bias = engine != null ? engine.stabilizer().biasDegPerS() : calibration.startBiasDegPerS();
            StabilizerConfig config = calibration.applyTo(s.toConfig(camera, bias), w, h);
            if (engine == null) {
                engine = new PacketStabilizer(new Stabilizer(config));
            } else {
                engine.stabilizer().configure(config); // keeps the calibration: its bias is in the config
            }
            widthPx = w;
            heightPx = h;
            policyDirty = true;
        }
        if (policyDirty) {
            policyDirty = false;
            SteadicamSettings s = settings.get();
            engine.setChip(h, chip.getEventExtractor());
            engine.setPolicies(s.offArrayPolicy(), s.lateEvents(), s.bufferLimitUs());
        }
    }

    /** jAER's plain AEChip reports 10 um; a pitch that is no plausible number (0.1 um to 1 mm) would make no camera. */
    private static double pitchUm(float um) {
        return um >= 0.1f && um <= 1000f ? um : 10.0;
    }
}
