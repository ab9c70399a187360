package io.github.imusteadicam.cli;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** The `steadicam` command: stabilize, inspect and report on event-camera recordings. */
@Command(name = "steadicam", mixinStandardHelpOptions = true, versionProvider = VersionProvider.class,
        description = "Gyro-based stabilization of DVS/DAVIS event recordings.",
        subcommands = {StabilizeCommand.class, CalibrateCommand.class, InfoCommand.class, ReportCommand.class, SimulateCommand.class, DemoCommand.class, DevicesCommand.class, JaerCommand.class, CommandLine.HelpCommand.class})
public final class SteadicamCli implements Runnable {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Override
    public void run() {
        spec.commandLine().usage(spec.commandLine().getOut());
    }

    /** The command line with this project's error handling (exit code 2 for bad input, 1 for failures). */
    public static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new SteadicamCli());
        ErrorHandling.install(cl);
        return cl;
    }

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(commandLine().execute(args));
    }
}
