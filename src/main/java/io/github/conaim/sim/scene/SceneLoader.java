package io.github.conaim.sim.scene;

import com.fasterxml.jackson.core.JsonParser;
import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.core.json.JsonReadFeature;
import com.fasterxml.jackson.databind.DeserializationFeature;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.json.JsonMapper;
import io.github.conaim.core.io.JsonMessages;
import io.github.conaim.core.io.TextFiles;
import io.github.conaim.sim.PioneerModel;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.List;

/**
 * Reads and validates scene files (format: {@code docs/scenes.md}). Every problem is reported as a
 * {@link SceneException} naming the file, the JSON path and the problem: malformed JSON, an unknown
 * or missing field, a wrong type, NaN or infinity, a non-positive size, a start region crossing a
 * wall, a robot overlapping an obstacle, a wall or another robot.
 *
 * <p>This class is the one place that knows the standard scenes ({@value #STANDARD_NAMES}): the
 * files of the repository's {@code scenes/} folder, shipped inside the jar under {@code scenes/}.
 * They load by name with {@link #loadStandard(String)} or {@link #resolve(String)}.
 */
public final class SceneLoader {

    /**
     * The scenes shipped on the classpath under {@code scenes/}: the thesis's (static, dynamic,
     * validation) and the Piagetian experiments' (touch, sound, track-*).
     */
    public static final String STANDARD_NAMES = "static, dynamic, validation, touch, sound, track-s1-slow,"
            + " track-s1-fast, track-s2-medium, track-s3-medium";

    private static final List<String> STANDARD = List.of(STANDARD_NAMES.split(", "));

    private static final ObjectMapper MAPPER = JsonMapper.builder()
            // NaN and Infinity are parsed so the validator can name them instead of a parse error.
            .enable(JsonReadFeature.ALLOW_NON_NUMERIC_NUMBERS)
            .enable(JsonParser.Feature.STRICT_DUPLICATE_DETECTION)
            .enable(DeserializationFeature.FAIL_ON_TRAILING_TOKENS)
            .build();


    private final PioneerModel model;

    /** A loader whose robot-overlap checks use the SPEC Pioneer P3-DX footprint. */
    public SceneLoader() {
        this(PioneerModel.P3DX);
    }

    /** @param model the robot whose footprint the overlap checks use */
    public SceneLoader(PioneerModel model) {
        this.model = model;
    }

    /** @return the names of the standard scenes shipped on the classpath */
    public static List<String> standardNames() {
        return STANDARD;
    }

    /**
     * Loads a scene file.
     *
     * @throws SceneException if the file is missing, unreadable or invalid
     */
    public Scene load(Path file) {
        java.util.Objects.requireNonNull(file, "file");
        String source = file.toString();
        String text;
        if (Files.isDirectory(file)) {
            throw new SceneException(source, "is a directory, expected a scene file (JSON)");
        }
        try {
            text = io.github.conaim.core.io.InputFiles.read(file, io.github.conaim.core.io.InputFiles.Kind.SCENE);
        } catch (NoSuchFileException e) {
            throw new SceneException(source, "file not found");
        } catch (TextFiles.NotTextException | io.github.conaim.core.io.InputFiles.RefusedException e) {
            throw new SceneException(source, e.getMessage());
        } catch (IOException e) {
            throw new SceneException(source, "cannot read file: " + e.getMessage());
        }
        return parse(text, source);
    }

    /**
     * Loads one of the standard scenes from the classpath ({@code scenes/NAME.json}).
     *
     * @param name one of {@link #standardNames()} (a {@code .json} suffix is accepted)
     * @throws SceneException if there is no such scene
     */
    public Scene loadStandard(String name) {
        java.util.Objects.requireNonNull(name, "name");
        String base = name.endsWith(".json") ? name.substring(0, name.length() - 5) : name;
        String resource = "scenes/" + base + ".json";
        String source = "classpath:" + resource;
        if (!STANDARD.contains(base)) {
            throw new SceneException(name, "$", "no such file and not a standard scene (standard: "
                    + STANDARD_NAMES + ")");
        }
        try (InputStream in = SceneLoader.class.getClassLoader().getResourceAsStream(resource)) {
            if (in == null) {
                throw new SceneException(source, "$", "resource missing from the classpath");
            }
            return parse(new String(in.readAllBytes(), StandardCharsets.UTF_8), source);
        } catch (IOException e) {
            throw new SceneException(source, "$", "cannot read resource: " + e.getMessage());
        }
    }

    /**
     * Loads {@code nameOrPath}: an existing file, else a standard scene by name (so
     * {@code scenes/static.json} works from the repository and from a jar alike).
     *
     * @throws SceneException if neither exists or the scene is invalid
     */
    public Scene resolve(String nameOrPath) {
        java.util.Objects.requireNonNull(nameOrPath, "nameOrPath");
        Path p = Path.of(nameOrPath);
        if (Files.exists(p)) {
            return load(p);
        }
        String file = p.getFileName() == null ? nameOrPath : p.getFileName().toString();
        String base = file.endsWith(".json") ? file.substring(0, file.length() - 5) : file;
        boolean plainName = nameOrPath.equals(base) || nameOrPath.equals(file)
                || nameOrPath.equals("scenes/" + file);
        if (plainName && STANDARD.contains(base)) {
            return loadStandard(base);
        }
        throw new SceneException(nameOrPath, "no such scene: neither a file nor a standard scene (file not"
                + " found; standard scenes by name: " + STANDARD_NAMES + ")");
    }

    /**
     * Parses and validates scene JSON.
     *
     * @param json   the document
     * @param source where it came from, used in error messages
     * @throws SceneException on any problem
     */
    public Scene parse(String json, String source) {
        JsonNode root;
        try {
            root = MAPPER.readTree(json);
        } catch (JsonProcessingException e) {
            String where = e.getLocation() == null ? ""
                    : " at line " + e.getLocation().getLineNr() + ", column " + e.getLocation().getColumnNr();
            throw new SceneException(source, "$", "malformed JSON" + where + ": "
                    + JsonMessages.clean(e.getOriginalMessage()));
        }
        try {
            return new SceneReader(source, model).scene(root);
        } catch (SceneException e) {
            throw e;
        } catch (IllegalArgumentException e) {
            // a geometry the physics library refuses although every value is in range
            throw new SceneException(source, "$", "cannot build the scene: " + e.getMessage());
        }
    }
}
