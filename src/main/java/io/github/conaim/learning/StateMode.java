package io.github.conaim.learning;

/** What the state of eq. 7.1 is computed from (thesis §7.5, SPEC §6). */
public enum StateMode {
    /** The 8 salience values, min–max normalised: 5^8 states. */
    SALIENCE,
    /** The 8 normalised sonar readings: 5^8 states. */
    SONAR,
    /** The 8 salience digits plus a 9th: how many central sonars read ≤ 0.5: 5^9 states. */
    SALIENCE_SONAR
}
