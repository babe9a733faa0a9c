package io.github.conaim.robot;

import java.util.Arrays;

/**
 * One reading of a bumper ring of contact sensors: per segment, whether it was in
 * contact during the last cycle, and the simulated time of its last contact since the reset.
 * Immutable; the arrays are copied in and out.
 *
 * @param timeMs        when the reading was taken, ms
 * @param inContact     per segment: touched at some physics step of the last cycle
 * @param lastContactMs per segment: time of the last contact, ms, or {@link #NEVER}
 */
public record BumperReading(long timeMs, boolean[] inContact, long[] lastContactMs) {

    /** {@link #lastContactMs} of a segment not touched since the reset. */
    public static final long NEVER = -1;

    /** Copies the arrays; both must have the same length. */
    public BumperReading {
        if (inContact.length != lastContactMs.length) {
            throw new IllegalArgumentException("inContact has " + inContact.length + " segments, lastContactMs "
                    + lastContactMs.length);
        }
        inContact = inContact.clone();
        lastContactMs = lastContactMs.clone();
    }

    /** @return a reading of {@code segments} segments never touched */
    public static BumperReading untouched(int segments, long timeMs) {
        long[] never = new long[segments];
        Arrays.fill(never, NEVER);
        return new BumperReading(timeMs, new boolean[segments], never);
    }

    /** @return the number of segments */
    public int segments() {
        return inContact.length;
    }

    /** @return a copy of the in-contact flags */
    @Override
    public boolean[] inContact() {
        return inContact.clone();
    }

    /** @return a copy of the last contact times */
    @Override
    public long[] lastContactMs() {
        return lastContactMs.clone();
    }

    /** @return whether segment {@code k} was in contact during the last cycle */
    public boolean inContact(int k) {
        return inContact[k];
    }

    /** @return segment {@code k}'s last contact time, ms, or {@link #NEVER} */
    public long lastContactMs(int k) {
        return lastContactMs[k];
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof BumperReading b && timeMs == b.timeMs && Arrays.equals(inContact, b.inContact)
                && Arrays.equals(lastContactMs, b.lastContactMs);
    }

    @Override
    public int hashCode() {
        return 31 * (31 * Long.hashCode(timeMs) + Arrays.hashCode(inContact)) + Arrays.hashCode(lastContactMs);
    }

    @Override
    public String toString() {
        return "BumperReading[t=" + timeMs + ", inContact=" + Arrays.toString(inContact) + ", lastContactMs="
                + Arrays.toString(lastContactMs) + "]";
    }
}
