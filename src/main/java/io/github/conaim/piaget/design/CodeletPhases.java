package io.github.conaim.piaget.design;

import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import io.github.conaim.core.Mind;
import java.util.function.Function;

/**
 * Finds the cycle phase each codelet of a mind runs in, for {@link MindGraph}: the phase the mind
 * schedules it in ({@link Mind#getPhase(Codelet)}), else the declared phase of a
 * {@link DeclaredCodelet}, else null.
 */
public final class CodeletPhases {

    private CodeletPhases() {
    }

    /**
     * @param mind the mind the codelets belong to
     * @return each codelet's phase, or null where it cannot be known
     */
    public static Function<Codelet, CyclePhase> of(Mind mind) {
        return c -> {
            CyclePhase fromMind = mind.getPhase(c);
            if (fromMind != null) {
                return fromMind;
            }
            return c instanceof DeclaredCodelet d ? d.getDeclaredPhase() : null;
        };
    }
}
