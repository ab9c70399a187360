package io.github.imusteadicam.cli;

import io.github.imusteadicam.io.ReaderOptions;
import picocli.CommandLine.Option;

/** --lenient and --salvage: the repairs a reader may make to a damaged recording, each counted and reported. */
final class ReaderRepairOptions {
    static final String LENIENT = "--lenient";
    static final String SALVAGE = "--salvage";

    @Option(names = LENIENT, description = "repair isolated timestamp spikes and short backward runs (the record gets "
            + "the previous record's time) instead of stopping; the repairs are counted and reported")
    boolean lenient;

    @Option(names = SALVAGE, description = "read a recording cut short up to its last complete record or packet, "
            + "and say how much was lost, instead of stopping")
    boolean salvage;

    ReaderOptions readerOptions() {
        return ReaderOptions.of(lenient, salvage);
    }
}
