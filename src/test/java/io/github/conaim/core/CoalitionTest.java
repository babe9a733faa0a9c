package io.github.conaim.core;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class CoalitionTest {

    private static Probe withActivation(String name, double a) throws Exception {
        Probe p = new Probe(name);
        p.setActivation(a);
        return p;
    }

    @Test
    void activationStartsAsTheMeanAndIsThenTheCoalitionsOwn() throws Exception {
        Probe a = withActivation("a", 0.2);
        Probe b = withActivation("b", 0.6);
        List<Codelet> members = new ArrayList<>(List.of(a, b));
        Coalition c = new Coalition(members);
        assertEquals(0.4, c.getActivation(), 1e-12, "(0.2 + 0.6) / 2");
        a.setActivation(1.0);
        assertEquals(0.4, c.getActivation(), 1e-12, "not recomputed by itself");
        assertEquals(0.8, c.calculateActivation(), 1e-12, "(1.0 + 0.6) / 2, without storing it");
        assertEquals(0.4, c.getActivation(), 1e-12);
        c.setActivation(2.5); // unbounded, as CST
        assertEquals(2.5, c.getActivation());
        assertSame(members, c.getCodeletsList());
    }

    @Test
    void emptyOrNullListsHaveNoActivation() {
        assertEquals(0.0, new Coalition(List.of()).getActivation());
        Coalition none = new Coalition(null);
        assertEquals(0.0, none.calculateActivation());
        assertEquals("Coalition [activation=0.0, ]", none.toString());
    }

    @Test
    void toStringListsAtMostTenCodelets() throws Exception {
        List<Codelet> many = new ArrayList<>();
        for (int i = 0; i < 12; i++) {
            many.add(withActivation("c" + i, 0.0));
        }
        Coalition c = new Coalition(many);
        c.setActivation(0.8);
        assertEquals("Coalition [activation=0.8, codeletsList=" + many.subList(0, 10) + "]", c.toString());
    }
}
