package io.github.conaim.app.report;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.Color;
import org.junit.jupiter.api.Test;

class ValidationPlotsTest {

    @Test
    void theMapRastersColoursAreWhiteAtRestAndSaturatedAtTheExtremes() {
        assertEquals(Color.WHITE, MapRaster.diverging(0), "M = 1: neither excited nor inhibited");
        assertEquals(new Color(0xb2, 0x18, 0x2b), MapRaster.diverging(1), "the most excited: red");
        assertEquals(new Color(0x21, 0x66, 0xac), MapRaster.diverging(-1), "the most inhibited: blue");
        assertEquals(MapRaster.diverging(1), MapRaster.diverging(7), "clamped");
        assertEquals(Color.WHITE, MapRaster.sequential(0), "no salience: white");
        assertEquals(new Color(0x0c, 0x2c, 0x84), MapRaster.sequential(1), "the run's largest: dark");
        assertEquals(30, MapRaster.STRIP_S, 1e-12, "120 s read as four strips of 30 s");
    }
}
