package io.github.conaim.app.cli;

import picocli.CommandLine.IVersionProvider;

/** Reports the version from the jar manifest, or "development" when run from classes. */
final class VersionProvider implements IVersionProvider {

    @Override
    public String[] getVersion() {
        String v = ConaimCli.class.getPackage().getImplementationVersion();
        return new String[] {"conaim-cst " + (v == null ? "development" : v)};
    }
}
