package io.github.conaim.piaget.design;

import io.github.conaim.core.BoundCodelet;
import io.github.conaim.core.Codelet;
import io.github.conaim.core.CyclePhase;
import java.util.Objects;

/**
 * A codelet that only has a declared shape: a name, a cycle phase, a CONAIM module and the
 * memories wired as its inputs and outputs. Its {@link #proc()} does nothing. It exists so that a
 * design's deployment step can build the codelet/memory graph of the thesis's figures (Figs. 6.7
 * and 7.2) before the real codelets are wired; a {@link DeclaredDeployment} is made of these.
 * It is a real {@link Codelet}: a stepped mind runs it, and it counts its runs.
 */
public final class DeclaredCodelet extends BoundCodelet {

    private final CyclePhase phase;
    private final ConaimModule module;
    private long runs;

    /**
     * @param name   the codelet's name
     * @param phase  the phase it is declared in
     * @param module the CONAIM module it stands for
     */
    public DeclaredCodelet(String name, CyclePhase phase, ConaimModule module) {
        setName(Objects.requireNonNull(name, "name"));
        this.phase = Objects.requireNonNull(phase, "phase");
        this.module = Objects.requireNonNull(module, "module");
    }

    /** @return the phase it was declared in */
    public CyclePhase getDeclaredPhase() {
        return phase;
    }

    /** @return the module it stands for */
    public ConaimModule getModule() {
        return module;
    }

    /** @return how many times {@link #proc()} ran */
    public synchronized long getRunCount() {
        return runs;
    }

    /** Nothing to bind: the memories were wired when it was declared. */

    /** Leaves the activation at 0, which meets the default threshold 0, so it runs every cycle. */

    /** Does nothing but count the run. */
    @Override
    public synchronized void proc() {
        runs++;
    }
}
