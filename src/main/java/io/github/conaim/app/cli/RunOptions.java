package io.github.conaim.app.cli;

import io.github.conaim.experiment.Profile;
import picocli.CommandLine;
import io.github.conaim.experiment.ExperimentConfig;
import java.nio.file.Path;
import picocli.CommandLine.Option;

/** Options shared by {@code run} and {@code reproduce}: parameters, resuming, progress. */
final class RunOptions {

    /** Reads a profile name as {@link Profile#parse} does. */
    static final class ProfileConverter implements CommandLine.ITypeConverter<Profile> {
        @Override
        public Profile convert(String value) {
            Profile p;
            try {
                p = Profile.parse(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
            return p; // a deprecated one is warned of when the command runs (ConaimCli.warnDeprecatedProfiles)
        }
    }

    @Option(names = "--profile", paramLabel = "PROFILE", converter = ProfileConverter.class,
            description = "Parameter profile: ${COMPLETION-CANDIDATES} (any case, '-' for '_'; default"
                    + " ${bundle:defaults.profile}, but reproduce runs ${bundle:defaults.main-job} unless given one);"
                    + " cst-thesis and calibrated are deprecated; see docs/resolutions.md.")
    Profile profile;

    @Option(names = "--config", paramLabel = "FILE",
            description = "JSON parameters (missing fields keep the SPEC defaults; see docs/reproduction-howto.md).")
    Path config;

    @Option(names = "--episodes", paramLabel = "N", description = "Training episodes (default 1000, or the config's).")
    Integer episodes;

    @Option(names = "--test-runs", paramLabel = "N", description = "Test runs after training (default 3; greedy on a frozen table under every profile but the"
            + " deprecated calibrated).")
    Integer testRuns;

    @Option(names = "--resume", description = "Continue interrupted runs from their last checkpoint.")
    boolean resume;

    @Option(names = "--no-progress",
            description = "No progress on stderr (a bar on a terminal, a plain line every few seconds otherwise).")
    boolean noProgress;

    /** @return the parameters: the file's (or the defaults), then the command-line overrides */
    ExperimentConfig parameters(Integer defaultEpisodes) {
        return parameters(profile(), defaultEpisodes);
    }

    /** @return the profile given, or {@link Profile#DEFAULT} */
    Profile profile() {
        return profile != null ? profile : Profile.DEFAULT;
    }

    /**
     * @param base the profile the parameters start from (null: the SPEC's defaults)
     * @return the parameters: {@code base}'s, then the file's, then the command-line overrides
     */
    ExperimentConfig parameters(Profile base, Integer defaultEpisodes) {
        return build(base == null ? ExperimentConfig.defaults() : base.config(), defaultEpisodes);
    }

    /** @return {@link #parameters(Integer)} for one configuration: the profile's parameters for it */
    ExperimentConfig parameters(io.github.conaim.experiment.Configuration c, Integer defaultEpisodes) {
        return parameters(profile(), c, defaultEpisodes);
    }

    /** @return {@link #parameters(Profile, Integer)} with {@code base}'s parameters for {@code c} */
    ExperimentConfig parameters(Profile base, io.github.conaim.experiment.Configuration c, Integer defaultEpisodes) {
        return build(base == null ? ExperimentConfig.defaults() : base.config(c), defaultEpisodes);
    }

    private ExperimentConfig build(ExperimentConfig base, Integer defaultEpisodes) {
        ExperimentConfig.Builder p = (config == null ? base : ExperimentConfig.load(config, base)).toBuilder();
        if (episodes != null) {
            p.episodes(episodes);
        } else if (defaultEpisodes != null && config == null) {
            p.episodes(defaultEpisodes);
        }
        if (testRuns != null) {
            p.testRuns(testRuns);
        }
        String source = config == null ? "command line" : config.toString();
        if (episodes != null && episodes <= 0) {
            throw new IllegalArgumentException("--episodes must be positive, got " + episodes);
        }
        if (testRuns != null && testRuns < 0) {
            throw new IllegalArgumentException("--test-runs must not be negative, got " + testRuns);
        }
        return p.build(source);
    }

    /** @return a path guard that knows this command's input files ({@code --config}) */
    PathGuard guard() {
        return new PathGuard().inputFile("--config", config);
    }

    /** @return the options as they would be passed again, for {@code --list-jobs} */
    String passThrough() {
        return (profile != null ? " --profile " + profile.label() : "") + passThroughWithoutProfile();
    }

    /** @return the options but {@code --profile} as they would be passed again */
    String passThroughWithoutProfile() {
        StringBuilder sb = new StringBuilder();
        if (config != null) {
            sb.append(" --config ").append(Shell.quote(config.toString()));
        }
        if (episodes != null) {
            sb.append(" --episodes ").append(episodes);
        }
        if (testRuns != null) {
            sb.append(" --test-runs ").append(testRuns);
        }
        return sb.toString();
    }
}
