package io.github.conaim.sim.scene;

import java.util.List;

/**
 * An external source that touches the attentive robot (Table 5.2): a small disc, a
 * "finger", that at each onset of its {@link Schedule} appears {@code startGap} metres outside the
 * robot's body along a bearing (robot frame, at the onset), moves straight towards the robot's
 * centre at {@code speed} until dyn4j reports its contact with the body, rests there until the
 * occurrence's {@code durationMs} is over (or stops where it is if it has not reached the body
 * after travelling {@code startGap + 2·radius}), then leaves. Its contacts are touches, not
 * collisions, and sonar and laser do not see it (a dyn4j sensor fixture: it presses without pushing). The bearing of each onset is drawn uniformly from
 * {@code bearingsDeg} with the episode's seed ({@code order = random}) or taken in turn
 * ({@code cycle}).
 *
 * @param name        name (may be empty)
 * @param radius      disc radius, m, &gt; 0
 * @param speed       approach speed, m/s, &gt; 0
 * @param startGap    gap between the disc and the body at the onset, m, &gt; 0
 * @param bearingsDeg bearings in the robot frame, degrees, counter-clockwise from the heading; at least one
 * @param random      true to draw each bearing, false to take them in turn
 * @param schedule    onsets and how long each touch lasts
 * @param rgb         colour
 */
public record TouchSource(String name, double radius, double speed, double startGap, List<Double> bearingsDeg,
        boolean random, Schedule schedule, int rgb) {

    /** Keeps an unmodifiable copy of the bearings. */
    public TouchSource {
        bearingsDeg = List.copyOf(bearingsDeg);
    }
}
