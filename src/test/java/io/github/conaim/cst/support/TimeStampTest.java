package io.github.conaim.cst.support;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

class TimeStampTest {

    @Test
    void formatsAndParsesInGmtWithCstsPatterns() {
        assertEquals("01:02:03.4", TimeStamp.getStringTimeStamp(3_723_004L, "HH:mm:ss.S"), "S is milliseconds");
        assertEquals(3_723_000L, TimeStamp.getLongTimeStamp("01:02:03"));
        assertEquals(3_720_000L, TimeStamp.getLongTimeStamp("01:02"), "HH:mm after HH:mm:ss");
        assertEquals(86_400_000L, TimeStamp.getLongTimeStamp("02/01/1970"), "day first");
        assertEquals(0L, TimeStamp.getLongTimeStamp("not a time"));
        assertEquals(0L, TimeStamp.getLongTimeStamp("xx", "HH:mm"));
        assertEquals(90_000L, TimeStamp.getLongTimeStamp("1:30", "mm:ss"));
        assertTrue(TimeStamp.isParseable("12:00", "HH:mm"));
        assertFalse(TimeStamp.isParseable("noon", "HH:mm"));
        assertFalse(TimeStamp.isParseable(null, "HH:mm"));
        assertEquals(3_723_000L, TimeStamp.getLongDelay("01:02:03"));
    }

    @Test
    void timesDatesAndPeriods() {
        long t = 86_400_000L + 23 * 3_600_000L + 30 * 60_000L + 15_000L; // 02/01/1970 23:30:15 GMT
        assertEquals("23:30", TimeStamp.getTime(t));
        assertEquals("02/01/1970", TimeStamp.getDate(t));
        assertEquals("02/01/1970 23:30", TimeStamp.getDateTime(t));
        assertEquals(23 * 3_600_000L + 30 * 60_000L, TimeStamp.getCanonicalTime(t), "to the minute, since midnight");
        assertTrue(TimeStamp.isInPeriod(t, "22:00", "06:00"), "across midnight");
        assertFalse(TimeStamp.isInPeriod(t, "06:00", "22:00"));
        assertFalse(TimeStamp.isInPeriod(t, "23:30", "23:45"), "strictly inside");
        assertEquals(7, TimeStamp.getInt("7"));
        assertEquals(0.5, TimeStamp.getDouble("0.5"));
        assertTrue(TimeStamp.getBoolean("TRUE"));
    }

    @Test
    void theStartTimeIsMeasuredOnTheWallClock() {
        TimeStamp.setStartTime();
        long since = TimeStamp.getTimeSinceStart();
        assertTrue(since >= 0 && since < 60_000, "since " + since);
        assertTrue(TimeStamp.getDelaySinceStart().matches("\\d\\d:\\d\\d:\\d\\d\\.\\d+"));
        assertTrue(TimeStamp.now().matches("\\d\\d/\\d\\d/\\d{4} \\d\\d:\\d\\d:\\d\\d\\.\\d{3}"));
        assertEquals(5L, new TimeStamp(5L).t);
        assertEquals(0L, new TimeStamp("garbage").t, "an unparseable text leaves 0, as in CST");
    }
}
