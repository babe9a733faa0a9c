package io.github.conaim.experiment.piaget;

import io.github.conaim.sim.scene.Scene;
import io.github.conaim.sim.scene.SceneException;
import io.github.conaim.sim.scene.SceneLoader;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** Loads the Piagetian scenes: a file if it exists, else {@code scenes/NAME.json} from the classpath. */
public final class PiagetScenes {

    private PiagetScenes() {
    }

    /**
     * @param nameOrPath a scene name ({@code touch}) or file
     * @return the validated scene
     * @throws SceneException if it is missing or invalid
     */
    public static Scene load(String nameOrPath) {
        SceneLoader loader = new SceneLoader();
        Path p = Path.of(nameOrPath);
        if (Files.isRegularFile(p)) {
            return loader.load(p);
        }
        String base = nameOrPath.endsWith(".json") ? nameOrPath.substring(0, nameOrPath.length() - 5) : nameOrPath;
        String resource = "scenes/" + base + ".json";
        try (InputStream in = PiagetScenes.class.getClassLoader().getResourceAsStream(resource)) {
            if (in == null) {
                throw new SceneException(nameOrPath, "$", "no such file and no scene " + resource + " on the classpath");
            }
            return loader.parse(new String(in.readAllBytes(), StandardCharsets.UTF_8), "classpath:" + resource);
        } catch (IOException e) {
            throw new SceneException("classpath:" + resource, "$", "cannot read: " + e.getMessage());
        }
    }
}
