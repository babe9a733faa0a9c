package io.github.conaim.sim;

/**
 * Something that happened to the attentive robot's senses, logged by the world for the
 * experiments' metrics: a touch source's first contact, or the onset of a beep.
 *
 * @param kind   what happened
 * @param timeMs when, ms since the reset (a touch: the end of the physics step that reported it)
 * @param x      where the source was, world x, m (a touch: the contact point)
 * @param y      where the source was, world y, m
 * @param source the scene element's label, e.g. {@code touches[0] "finger"}
 */
public record StimulusEvent(Kind kind, double timeMs, double x, double y, String source) {

    /** The kind of stimulus. */
    public enum Kind {
        /** A touch source touched the body. */
        TOUCH,
        /** A sound source started a beep. */
        SOUND
    }
}
