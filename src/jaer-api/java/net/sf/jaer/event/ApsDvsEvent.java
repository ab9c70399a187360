package net.sf.jaer.event;

import eu.seebetter.ini.chips.davis.imu.IMUSample;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.event.ApsDvsEvent}: the mixed DAVIS event of the legacy path; DVS
 * events, APS samples and IMU samples share one packet and are told apart by {@link #getReadoutType()}.
 */
public class ApsDvsEvent extends PolarityEvent {

    public enum ReadoutType {
        Null(3), DVS(3), ResetRead(0), SignalRead(1), SOF(3), EOF(3), SOE(3), EOE(3), IMU(3);

        public final int code;

        ReadoutType(int code) {
            this.code = code;
        }
    }

    public enum ColorFilter {
        W, R, G, B
    }

    private ReadoutType readoutType = ReadoutType.Null;
    private int adcSample;
    private IMUSample imuSample;
    private ColorFilter colorFilter = ColorFilter.W;

    public ApsDvsEvent() {
    }

    @Override
    public void reset() {
        super.reset();
        readoutType = ReadoutType.Null;
        adcSample = 0;
        imuSample = null;
        colorFilter = ColorFilter.W;
    }

    public int getAdcSample() {
        return adcSample;
    }

    public void setAdcSample(int adcSample) {
        this.adcSample = adcSample;
    }

    public void setDvsType() {
        readoutType = ReadoutType.DVS;
    }

    public ReadoutType getReadoutType() {
        return readoutType;
    }

    public void setReadoutType(ReadoutType readoutType) {
        this.readoutType = readoutType;
    }

    /**
     * From a plain PolarityEvent: copies it and makes this a DVS event. From an ApsDvsEvent: also copies ADC sample,
     * readout type, colour filter and the IMUSample reference (shared, not cloned).
     */
    @Override
    public void copyFrom(BasicEvent src) {
        super.copyFrom(src);
        if (src instanceof ApsDvsEvent) {
            ApsDvsEvent e = (ApsDvsEvent) src;
            adcSample = e.adcSample;
            readoutType = e.readoutType;
            imuSample = e.imuSample;
            colorFilter = e.colorFilter;
        } else {
            adcSample = 0;
            readoutType = ReadoutType.DVS;
            imuSample = null;
            colorFilter = ColorFilter.W;
        }
    }

    public boolean isValidData() {
        return readoutType != ReadoutType.Null;
    }

    public boolean isApsData() {
        switch (readoutType) {
            case ResetRead:
            case SignalRead:
            case SOF:
            case EOF:
            case SOE:
            case EOE:
                return true;
            default:
                return false;
        }
    }

    public boolean isDVSEvent() {
        return readoutType == ReadoutType.DVS;
    }

    public boolean isResetRead() {
        return readoutType == ReadoutType.ResetRead;
    }

    public boolean isSignalRead() {
        return readoutType == ReadoutType.SignalRead;
    }

    public boolean isStartOfFrame() {
        return readoutType == ReadoutType.SOF;
    }

    public boolean isEndOfFrame() {
        return readoutType == ReadoutType.EOF;
    }

    public boolean isStartOfExposure() {
        return readoutType == ReadoutType.SOE;
    }

    public boolean isEndOfExposure() {
        return readoutType == ReadoutType.EOE;
    }

    public boolean isImuSample() {
        return readoutType == ReadoutType.IMU;
    }

    public IMUSample getImuSample() {
        return imuSample;
    }

    /** A non-null sample makes this an IMU event; null turns an IMU event back into a Null one. */
    public void setImuSample(IMUSample imuSample) {
        this.imuSample = imuSample;
        if (imuSample != null) {
            readoutType = ReadoutType.IMU;
        } else if (readoutType == ReadoutType.IMU) {
            readoutType = ReadoutType.Null;
        }
    }

    public ColorFilter getColorFilter() {
        return colorFilter;
    }

    public void setColorFilter(ColorFilter colorFilter) {
        this.colorFilter = colorFilter;
    }

    @Override
    public String toString() {
        return super.toString() + ", adcSample=" + adcSample + ", readoutType=" + readoutType;
    }
}
