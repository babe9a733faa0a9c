package io.github.conaim.piaget.design;

import java.util.Objects;

/**
 * One CONAIM module an experiment involves (step 3 of Fig. 5.1) and what it does in it.
 *
 * @param module the module
 * @param role   its role in this experiment
 */
public record ModuleUse(ConaimModule module, String role) {

    /** Checks that both parts are given. */
    public ModuleUse {
        Objects.requireNonNull(module, "module");
        Objects.requireNonNull(role, "role");
        if (role.isBlank()) {
            throw new IllegalArgumentException("module " + module + " needs a role");
        }
    }
}
