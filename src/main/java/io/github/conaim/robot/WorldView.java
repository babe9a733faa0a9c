package io.github.conaim.robot;

import java.awt.image.BufferedImage;

/**
 * A body's capability: a picture of its world from above, for a person to watch (it is no sense:
 * no codelet reads it). The simulated world has it ({@code io.github.conaim.sim.SimOutsideCommunication});
 * {@code io.github.conaim.agent.Environment#render()} needs it.
 */
public interface WorldView {

    /** @return the width in pixels of every picture {@link #drawView} returns */
    int viewWidth();

    /** @return the height in pixels of every picture {@link #drawView} returns */
    int viewHeight();

    /**
     * Draws the world as it is now: walls, obstacles, robots, the body's sensors, and what the mind
     * attends to.
     *
     * @param winner   the attentional winner's index among the body's range sensors, or −1 for none
     * @param salience the salience map to draw beside the world, or null for none
     * @param caption  a line of text to draw on the picture, or empty for the body's own
     * @return a new RGB picture of {@link #viewWidth()} × {@link #viewHeight()} pixels
     */
    BufferedImage drawView(int winner, double[] salience, String caption);
}
