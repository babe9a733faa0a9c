package io.github.conaim.experiment.piaget;

import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneException;
import io.github.conaim.sim.scene.SceneLoader;

/**
 * Loads the Piagetian scenes: a file if it exists, else a standard scene by name.
 *
 * @deprecated the standard scenes, the Piagetian ones included, are known to
 *             {@link SceneLoader}: use {@code new SceneLoader().resolve(nameOrPath)}
 */
@Deprecated
public final class PiagetScenes {

    private PiagetScenes() {
    }

    /**
     * @param nameOrPath a scene name ({@code touch}) or file
     * @return the validated scene
     * @throws SceneException if it is missing or invalid
     * @deprecated use {@link SceneLoader#resolve(String)}
     */
    @Deprecated
    public static Scene load(String nameOrPath) {
        return new SceneLoader().resolve(nameOrPath);
    }
}
