package io.github.conaim.app.cli;

import picocli.CommandLine.ITypeConverter;
import picocli.CommandLine.TypeConversionException;

/**
 * The upper (and lower) limits of the command line's counts, checked as the arguments are parsed,
 * before anything runs: a count past its limit would run for days or exhaust memory, never finish
 * a useful job. Each limit is documented in the option's help and in {@code docs/reproduction-howto.md}.
 * The message is the one every option uses: {@code --rounds: must be in [1, 1000], got 2147483647}.
 */
final class Counts {

    /** Rounds of {@code bench world}. */
    static final int MAX_ROUNDS = 1000;
    /** Frames of {@code demo --frames}. */
    static final int MAX_FRAMES = 1_000_000;
    /** Seeds of {@code reproduce}, {@code piaget} and {@code probe-state}. */
    static final int MAX_SEEDS = 1000;
    /** Jobs in parallel. */
    static final int MAX_JOBS = 256;
    /** Jobs per printed command of {@code sweep --list-jobs}. */
    static final int MAX_BATCH = 100_000;
    /** Episodes of {@code probe-state} and {@code demo} (as the parameters' {@code episodes}). */
    static final int MAX_EPISODES = 10_000_000;
    /** Held-out episodes and horizons of {@code probe-state}. */
    static final int MAX_PROBE = 1_000_000;
    /** Image widths, pixels. */
    static final int MAX_WIDTH = 10_000;

    private Counts() {
    }

    /** A count in [{@code min}, {@code max}]. */
    abstract static class Bounded implements ITypeConverter<Integer> {
        private final int min;
        private final int max;

        Bounded(int min, int max) {
            this.min = min;
            this.max = max;
        }

        @Override
        public Integer convert(String text) {
            long v;
            try {
                v = Long.parseLong(text.trim());
            } catch (NumberFormatException e) {
                throw new TypeConversionException("'" + text + "' is not an int");
            }
            if (v < min || v > max) {
                throw new TypeConversionException("must be in [" + min + ", " + max + "], got " + text.trim());
            }
            return (int) v;
        }
    }

    /** {@code --rounds}. */
    static final class Rounds extends Bounded {
        Rounds() {
            super(1, MAX_ROUNDS);
        }
    }

    /** {@code --frames}. */
    static final class Frames extends Bounded {
        Frames() {
            super(1, MAX_FRAMES);
        }
    }

    /** {@code --seeds}. */
    static final class Seeds extends Bounded {
        Seeds() {
            super(1, MAX_SEEDS);
        }
    }

    /** {@code --jobs}. */
    static final class Jobs extends Bounded {
        Jobs() {
            super(1, MAX_JOBS);
        }
    }

    /** {@code --batch}. */
    static final class Batch extends Bounded {
        Batch() {
            super(1, MAX_BATCH);
        }
    }

    /** {@code --episodes} of the commands that do not take it from the parameters. */
    static final class Episodes extends Bounded {
        Episodes() {
            super(0, MAX_EPISODES);
        }
    }

    /** {@code --held-out}, {@code --horizon}. */
    static final class Probe extends Bounded {
        Probe() {
            super(1, MAX_PROBE);
        }
    }

    /** {@code --width}. */
    static final class Width extends Bounded {
        Width() {
            super(1, MAX_WIDTH);
        }
    }
}
