package io.github.conaim.piaget.design;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Mind;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.util.function.Function;

/**
 * Finds the cycle phase each codelet of a mind runs in, for {@link MindGraph}.
 *
 * <p>Why reflection: {@code Mind.getPhase(Codelet)} is being added to the core on another branch.
 * Until it lands, the phase is known only for {@link DeclaredCodelet}s; once it lands this class
 * reads every codelet's phase from the mind with no change here (and the lookup can then become a
 * plain {@code mind::getPhase}). A phase that cannot be known is reported as null.
 */
public final class CodeletPhases {

    private static final Method GET_PHASE = find();

    private CodeletPhases() {
    }

    /**
     * @param mind the mind the codelets belong to
     * @return each codelet's phase, or null where it cannot be known
     */
    public static Function<Codelet, CyclePhase> of(Mind mind) {
        return c -> {
            CyclePhase fromMind = fromMind(mind, c);
            if (fromMind != null) {
                return fromMind;
            }
            return c instanceof DeclaredCodelet d ? d.getDeclaredPhase() : null;
        };
    }

    /** @return whether the core's mind reports phases itself */
    public static boolean mindReportsPhases() {
        return GET_PHASE != null;
    }

    private static CyclePhase fromMind(Mind mind, Codelet c) {
        if (GET_PHASE == null) {
            return null;
        }
        try {
            return (CyclePhase) GET_PHASE.invoke(mind, c);
        } catch (IllegalAccessException | InvocationTargetException e) {
            throw new IllegalStateException("Mind.getPhase failed for codelet " + c.getName(), e);
        }
    }

    private static Method find() {
        try {
            Method m = Mind.class.getMethod("getPhase", Codelet.class);
            return m.getReturnType() == CyclePhase.class ? m : null;
        } catch (NoSuchMethodException e) {
            return null;
        }
    }
}
