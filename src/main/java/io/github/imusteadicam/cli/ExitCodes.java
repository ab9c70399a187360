package io.github.imusteadicam.cli;

/**
 * The exit codes of every command: 0 done, 1 the processing failed (damaged input, I/O error, a refused
 * calibration, no IMU), 2 the command line is wrong (unknown option, bad value, an output that would
 * replace an input, a missing input file), found before anything was written.
 */
public final class ExitCodes {
    public static final int OK = 0;
    public static final int FAILURE = 1;
    public static final int USAGE = 2;

    private ExitCodes() {}
}
