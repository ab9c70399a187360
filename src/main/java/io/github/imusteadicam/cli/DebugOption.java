package io.github.imusteadicam.cli;

import picocli.CommandLine.Option;

/** --debug: show the stack trace of an error (read by {@link ErrorHandling} from the arguments). */
final class DebugOption {
    @Option(names = "--debug", description = "show stack traces of errors")
    boolean debug;
}
