package io.github.conaim.robot;

/**
 * Hearing, a sense of a body beyond {@link OutsideCommunication} (the real Pioneer had none,
 * thesis §7.2): a left/right microphone pair. A body that has it implements this interface next
 * to its other capabilities; the hearing sense of an agent reads it.
 */
public interface Microphones {

    /** @return the microphones: {left intensity, right intensity}, 0 in silence (intensity 1 = a level-1 source at 1 m) */
    Sensor<double[]> getMicrophones();
}
