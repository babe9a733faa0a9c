package io.github.conaim.cst.attention;

import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.conaim.core.CodeletFailedException;
import io.github.conaim.core.Mind;
import java.util.concurrent.CopyOnWriteArrayList;

/** Helpers of the CST-style codelets' tests. */
final class CstTesting {

    private CstTesting() {
    }

    /** @return the floats, as CST's lists hold them */
    static CopyOnWriteArrayList<Float> floats(double... v) {
        CopyOnWriteArrayList<Float> l = new CopyOnWriteArrayList<>();
        for (double x : v) {
            l.add((float) x);
        }
        return l;
    }

    /** Steps the mind, which must fail with an IllegalStateException; @return its message */
    static String stepFails(Mind mind) {
        CodeletFailedException e = assertThrows(CodeletFailedException.class, mind::step);
        return assertInstanceOf(IllegalStateException.class, e.getCause()).getMessage();
    }
}
