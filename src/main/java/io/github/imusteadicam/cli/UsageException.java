package io.github.imusteadicam.cli;

/** A command line that cannot be run as given (exit code 2); thrown before anything is written. */
public final class UsageException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    public UsageException(String message) {
        super(message);
    }
}
