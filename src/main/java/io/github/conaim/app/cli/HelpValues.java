package io.github.conaim.app.cli;

import io.github.conaim.experiment.Profile;
import java.util.Arrays;
import java.util.ListResourceBundle;
import java.util.stream.Collectors;

/**
 * The values {@code --help} quotes from the code's own constants rather than from its text, as the
 * command line's resource bundle: a description writes {@code ${bundle:defaults.profile}} and reads
 * {@link Profile#DEFAULT}'s label, so that the help cannot drift from what the commands do.
 *
 * <ul>
 *   <li>{@value #PROFILE}: the label of {@link Profile#DEFAULT}, the profile of every command that
 *       takes {@code --profile} when none is given;</li>
 *   <li>{@value #MAIN_JOB}: the labels of {@link Profile#MAIN_JOB}, comma-separated, the profiles a
 *       plain {@code reproduce} runs;</li>
 *   <li>{@value #PROFILES}: every profile's label, comma-separated, deprecated ones included.</li>
 * </ul>
 */
final class HelpValues extends ListResourceBundle {

    /** The key of the default profile's label. */
    static final String PROFILE = "defaults.profile";
    /** The key of the main job's profiles. */
    static final String MAIN_JOB = "defaults.main-job";
    /** The key of every profile's label. */
    static final String PROFILES = "defaults.profiles";

    /** @return the main job's profiles as {@code reproduce --profiles} takes them */
    static String mainJob() {
        return Profile.MAIN_JOB.stream().map(Profile::label).collect(Collectors.joining(","));
    }

    @Override
    protected Object[][] getContents() {
        return new Object[][] {
            {PROFILE, Profile.DEFAULT.label()},
            {MAIN_JOB, mainJob()},
            {PROFILES, Arrays.stream(Profile.values()).map(Profile::label).collect(Collectors.joining(", "))},
        };
    }
}
