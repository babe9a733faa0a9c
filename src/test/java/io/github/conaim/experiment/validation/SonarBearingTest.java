package io.github.conaim.experiment.validation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.conaim.robot.Pose;
import org.junit.jupiter.api.Test;

class SonarBearingTest {

    private static final Pose FACING_UP = new Pose(0, 0, Math.PI / 2); // the validation scene's robot

    @Test
    void bearingIsMeasuredFromTheHeadingCounterClockwise() {
        assertEquals(0.0, SonarBearing.bearing(FACING_UP, 0, 1.5), 1e-15); // straight ahead
        assertEquals(Math.PI / 2, SonarBearing.bearing(FACING_UP, -1, 0), 1e-15); // to its left
        assertEquals(-Math.PI / 4, SonarBearing.bearing(FACING_UP, 1, 1), 1e-15); // front right
        assertEquals(Math.PI, SonarBearing.bearing(FACING_UP, 0, -1), 1e-15); // behind: wrapped to +π
        // the observer's position counts, not only its heading
        assertEquals(Math.PI / 2, SonarBearing.bearing(new Pose(2, 3, 0), 2, 4), 1e-15);
    }

    @Test
    void bearingMapsToTheNearestSonarHeading() {
        // headings +90 +50 +30 +10 -10 -30 -50 -90 degrees
        assertEquals(0, SonarBearing.nearestIndex(Math.toRadians(75)));
        assertEquals(1, SonarBearing.nearestIndex(Math.toRadians(60)));
        assertEquals(2, SonarBearing.nearestIndex(Math.toRadians(33)));
        assertEquals(4, SonarBearing.nearestIndex(Math.toRadians(-4)));
        assertEquals(5, SonarBearing.nearestIndex(Math.toRadians(-35)));
        assertEquals(6, SonarBearing.nearestIndex(-Math.PI / 4)); // -45: 5 from -50, 15 from -30
        assertEquals(7, SonarBearing.nearestIndex(Math.toRadians(-80)));
        // dead ahead is 10 degrees from sonars 3 and 4 alike: the lower index
        assertEquals(3, SonarBearing.nearestIndex(0.0));
        // behind the robot: the nearest side sonar
        assertEquals(0, SonarBearing.nearestIndex(Math.toRadians(150)));
        assertEquals(7, SonarBearing.nearestIndex(Math.toRadians(-150)));
        // angles are wrapped first: 360 + 60 degrees is 60
        assertEquals(1, SonarBearing.nearestIndex(Math.toRadians(420)));
    }

    @Test
    void onlyTheFrontHalfPlaneIsInView() {
        assertTrue(SonarBearing.inFront(0));
        assertTrue(SonarBearing.inFront(Math.PI / 2));
        assertTrue(SonarBearing.inFront(-Math.PI / 2));
        assertFalse(SonarBearing.inFront(Math.PI / 2 + 1e-9));
        assertFalse(SonarBearing.inFront(Math.PI));
    }

    @Test
    void wrapGivesTheHalfOpenInterval() {
        assertEquals(Math.PI, SonarBearing.wrap(-Math.PI), 1e-15);
        assertEquals(Math.PI, SonarBearing.wrap(Math.PI), 1e-15);
        assertEquals(-Math.PI / 2, SonarBearing.wrap(3 * Math.PI / 2), 1e-15);
        assertEquals(0.5, SonarBearing.wrap(0.5 + 4 * Math.PI), 1e-12);
    }
}
