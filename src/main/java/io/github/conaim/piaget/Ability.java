package io.github.conaim.piaget;

import com.fasterxml.jackson.annotation.JsonValue;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Optional;
import java.util.stream.Collectors;

/**
 * The abilities the thesis's sensorimotor experiments are organised by (Chapter 5), one per table
 * (Handle objects spans Tables 5.3 and 5.4). Each constant keeps the thesis's wording as its
 * {@link #thesisName() name}, plus the short label the project uses for it.
 */
public enum Ability {
    /** Table 5.1. */
    TRACK_OBJECTS("Track objects", "track objects"),
    /** Table 5.2; the ability Chapter 7's experiments address (substage 2, Table 7.1). */
    SEARCH_FOR_TOUCH_AND_SOUND_SOURCE("Search for touch and sound source", "search for touch and sound source"),
    /** Tables 5.3 and 5.4 ("Handle objects (Affordance)" in the chapter's list). */
    HANDLE_OBJECTS("Handle objects", "handle objects", "Handle objects (Affordance)", "affordance"),
    /** Table 5.5. */
    INTER_MODAL_PERCEPTION("Inter-modal perception", "inter-modal perception"),
    /** Table 5.6. */
    OBJECT_PERMANENCE("Concept of Object Permanence", "object permanence"),
    /** Table 5.7, headed "Perceptual constancy - Constancy of form". */
    CONSTANCY_OF_FORM("Constancy of form", "constancy of form", "Perceptual constancy - Constancy of form"),
    /** Table 5.8, headed "Perceptual constancy - Constancy of greatness". */
    CONSTANCY_OF_GREATNESS("Constancy of greatness", "constancy of greatness",
            "Perceptual constancy - Constancy of greatness"),
    /** Table 5.9. */
    INDIRECT_LEARNING("Indirect Learning", "indirect learning"),
    /** Table 5.10. */
    FEARS("Inherent and Non-Inherent Fears and their Modification throughout Time", "fears"),
    /** Table 5.11. */
    OBJECT_MODIFICATION("Object Modification as to Avoid Pain/Fear", "object modification");

    private final String thesisName;
    private final String shortName;
    private final List<String> keys;

    Ability(String thesisName, String shortName, String... aliases) {
        this.thesisName = thesisName;
        this.shortName = shortName;
        List<String> k = new ArrayList<>();
        k.add(Names.key(name()));
        k.add(Names.key(thesisName));
        k.add(Names.key(shortName));
        Arrays.stream(aliases).map(Names::key).forEach(k::add);
        this.keys = List.copyOf(k);
    }

    /** @return the ability's name in the thesis's wording, as used in the catalog and its JSON */
    @JsonValue
    public String thesisName() {
        return thesisName;
    }

    /** @return the short lower-case label, e.g. "fears" */
    public String shortName() {
        return shortName;
    }

    /**
     * Finds the ability a user or a file names: the thesis name, the short label, the enum constant
     * or a table heading, in any case and ignoring spaces, hyphens and underscores.
     *
     * @param text the name to look up
     * @return the ability, or empty when nothing matches
     */
    public static Optional<Ability> lookup(String text) {
        String k = Names.key(text);
        if (k.isEmpty()) {
            return Optional.empty();
        }
        return Arrays.stream(values()).filter(a -> a.keys.contains(k)).findFirst();
    }

    /**
     * Like {@link #lookup} but fails on an unknown name.
     *
     * @param text the name to look up
     * @return the ability
     * @throws IllegalArgumentException naming the value and the known abilities
     */
    public static Ability parse(String text) {
        return lookup(text).orElseThrow(() -> new IllegalArgumentException(
                "unknown ability '" + text + "'; known abilities: " + knownNames()));
    }

    /** @return "TRACK_OBJECTS (Track objects), ..." for error messages and help */
    public static String knownNames() {
        return Arrays.stream(values()).map(a -> a.name() + " (" + a.thesisName + ")")
                .collect(Collectors.joining(", "));
    }

    @Override
    public String toString() {
        return thesisName;
    }
}
