package io.github.conaim.cst.support;

import java.text.ParseException;
import java.text.SimpleDateFormat;
import java.util.Date;
import java.util.TimeZone;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * CST 1.6's time-stamp helpers ({@code br.unicamp.cst.support.TimeStamp}) with CST's names and
 * behaviour, so that CST code that uses them ports by changing imports. Times are milliseconds;
 * every format is a {@link SimpleDateFormat} pattern read in GMT, as CST reads them (so
 * {@code "HH:mm:ss.S"} shows milliseconds in its {@code S} field, not tenths).
 *
 * <ul>
 *   <li>{@link #setStartTime()}, {@link #getTimeSinceStart()} and {@link #getDelaySinceStart()}
 *       measure the wall clock, as CST does; a stepped {@code core.Mind} keeps simulated time in
 *       its own clock, which these do not read;</li>
 *   <li>{@link #getLongTimeStamp(String)} tries CST's patterns in CST's order ({@code HH:mm:ss},
 *       {@code HH:mm}, then dates with and without times, day first, then month first) and gives 0
 *       when none parses;</li>
 *   <li>a text that does not parse gives 0, as in CST; CST prints the exception, this port logs it
 *       at debug level, since the library never prints. CST's {@code printTime}, {@code printDate}
 *       and {@code printDateTime}, which print to standard output, are left out for that reason:
 *       print {@link #getTime}, {@link #getDate} or {@link #getDateTime} yourself.</li>
 * </ul>
 *
 * <pre>{@code
 * TimeStamp.getStringTimeStamp(3_723_004L, "HH:mm:ss.S");   // "01:02:03.4"
 * TimeStamp.getLongTimeStamp("01:02:03");                    // 3_723_000
 * TimeStamp.isInPeriod(TimeStamp.getLongTimeStamp("23:30"), "22:00", "06:00"); // true: across midnight
 * }</pre>
 */
public class TimeStamp {

    private static final Logger LOG = LoggerFactory.getLogger(TimeStamp.class);

    /** CST's patterns, in the order {@link #getLongTimeStamp(String)} tries them. */
    private static final String[] PATTERNS = {"HH:mm:ss", "HH:mm", "dd/MM/yyyy HH:mm:ss", "dd/MM/yyyy HH:mm",
        "dd/MM/yy HH:mm:ss", "dd/MM/yy HH:mm", "dd/MM/yyyy", "dd/MM/yy", "d/M/yy", "M/d/yyyy", "M/d/yy"};

    private static volatile long startTime;

    /** The time stamp, ms. */
    long t;

    /** @param n the time stamp, ms */
    public TimeStamp(long n) {
        t = n;
    }

    /**
     * @param ts a time of day {@code hh:mm:ss}, read as {@link java.sql.Time#valueOf(String)} reads
     *           it (in the JVM's time zone, as CST does); 0 when it does not parse
     */
    public TimeStamp(String ts) {
        try {
            t = java.sql.Time.valueOf(ts).getTime();
        } catch (IllegalArgumentException | NullPointerException e) {
            LOG.debug("TimeStamp: '{}' is not hh:mm:ss", ts);
        }
    }

    /** Marks now (the wall clock) as the start that {@link #getTimeSinceStart()} measures from. */
    public static void setStartTime() {
        startTime = System.currentTimeMillis();
    }

    /** @return wall-clock milliseconds since {@link #setStartTime()} (since the epoch before it) */
    public static long getTimeSinceStart() {
        return System.currentTimeMillis() - startTime;
    }

    /** @return {@link #getTimeSinceStart()} as {@code HH:mm:ss.S} */
    public static String getDelaySinceStart() {
        return getTimeSinceStart("HH:mm:ss.S");
    }

    /** @return {@link #getTimeSinceStart()} in the pattern {@code format} */
    public static String getTimeSinceStart(String format) {
        return getStringTimeStamp(getTimeSinceStart(), format);
    }

    /** @return whether {@code s} parses with the pattern {@code f} (a bad pattern parses nothing) */
    public static boolean isParseable(String s, String f) {
        return parse(s, f) != null;
    }

    /** @return {@code ts} in the first of CST's patterns that parses it, ms in GMT; 0 when none does */
    public static long getLongTimeStamp(String ts) {
        for (String p : PATTERNS) {
            Date d = parse(ts, p);
            if (d != null) {
                return d.getTime();
            }
        }
        return 0L;
    }

    /** @return {@code ts} in the pattern {@code format}, ms in GMT; 0 when it does not parse */
    public static long getLongTimeStamp(String ts, String format) {
        Date d = parse(ts, format);
        if (d == null) {
            LOG.debug("TimeStamp: '{}' does not parse as {}", ts, format);
            return 0L;
        }
        return d.getTime();
    }

    /** @return {@code tl} (ms) in the pattern {@code fs}, in GMT */
    public static String getStringTimeStamp(long tl, String fs) {
        return gmt(fs).format(new Date(tl));
    }

    /** @return {@link #getLongTimeStamp(String)} of {@code ts} less that of {@code "00:00:00"} (which is 0) */
    public static long getLongDelay(String ts) {
        return getLongTimeStamp(ts) - getLongTimeStamp("00:00:00");
    }

    /** @return {@code t} as {@code HH:mm} */
    public static String getTime(long t) {
        return getStringTimeStamp(t, "HH:mm");
    }

    /** @return {@code t} as {@code dd/MM/yyyy} */
    public static String getDate(long t) {
        return getStringTimeStamp(t, "dd/MM/yyyy");
    }

    /** @return {@code t} as {@code dd/MM/yyyy HH:mm} */
    public static String getDateTime(long t) {
        return getStringTimeStamp(t, "dd/MM/yyyy HH:mm");
    }

    /** @return {@link Integer#parseInt} of {@code s} */
    public static int getInt(String s) {
        return Integer.parseInt(s);
    }

    /** @return {@link Double#parseDouble} of {@code s} */
    public static double getDouble(String s) {
        return Double.parseDouble(s);
    }

    /** @return {@link Boolean#parseBoolean} of {@code s} */
    public static boolean getBoolean(String s) {
        return Boolean.parseBoolean(s);
    }

    /** @return the time of day of {@code t} to the minute, as ms since midnight GMT */
    public static long getCanonicalTime(long t) {
        return getLongTimeStamp(getTime(t));
    }

    /**
     * @param t   a time, ms
     * @param ini the period's start, a time of day such as {@code "22:00"}
     * @param fim its end; before {@code ini}, the period runs across midnight
     * @return whether {@code t}'s time of day, to the minute, lies strictly inside the period
     */
    public static boolean isInPeriod(long t, String ini, String fim) {
        long ti = getLongTimeStamp(ini);
        long tf = getLongTimeStamp(fim);
        long tm = getLongTimeStamp(getTime(t));
        return tf < ti ? tm > ti || tm < tf : tm > ti && tm < tf;
    }

    /** @return the wall clock's now as {@code dd/MM/yyyy HH:mm:ss.SSS} in GMT */
    public static String now() {
        return getStringTimeStamp(System.currentTimeMillis(), "dd/MM/yyyy HH:mm:ss.SSS");
    }

    private static SimpleDateFormat gmt(String pattern) {
        SimpleDateFormat f = new SimpleDateFormat(pattern);
        f.setTimeZone(TimeZone.getTimeZone("GMT"));
        return f;
    }

    private static Date parse(String s, String pattern) {
        if (s == null || pattern == null) {
            return null;
        }
        try {
            return gmt(pattern).parse(s);
        } catch (ParseException | IllegalArgumentException e) {
            return null;
        }
    }
}
