package io.github.imusteadicam.cli;

import picocli.CommandLine;

/** The version from the jar manifest (set by Maven), or "development" when run from classes. */
final class VersionProvider implements CommandLine.IVersionProvider {
    @Override
    public String[] getVersion() {
        String v = SteadicamCli.class.getPackage().getImplementationVersion();
        return new String[] {"steadicam " + (v != null ? v : "development")};
    }
}
