package io.github.conaim.attention;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class NoInhibitionOfReturnTest {

    @Test
    void winnersLastAsLongAsTheSpecCourseButLeaveTheMapAtOne() {
        NoInhibitionOfReturn ior = NoInhibitionOfReturn.lastingAs(IorParameters.DEFAULTS);
        assertEquals(8000, ior.courseMs()); // 2000 + 2000 + 4000
        Winner w = new Winner(3, 1000, Winner.Origin.EXOGENOUS);
        assertFalse(ior.isOver(w, 9000)); // Δ = 8000: still in
        assertTrue(ior.isOver(w, 9001));
        double[] map = new double[8];
        for (long t = 1000; t <= 9000; t += 100) {
            AttentionalMap.compute(new java.util.ArrayList<>(List.of(w)), t, ior, map);
            assertArrayEquals(new double[] {1, 1, 1, 1, 1, 1, 1, 1}, map, 0.0, "t=" + t);
        }
        assertThrows(IllegalArgumentException.class, () -> new NoInhibitionOfReturn(-1));
    }
}
