package io.github.conaim.piaget;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Optional;
import org.junit.jupiter.api.Test;

class AbilityTest {

    @Test
    void lookupAcceptsThesisNameShortNameConstantAndHeading() {
        assertEquals(Optional.of(Ability.TRACK_OBJECTS), Ability.lookup("Track objects"));
        assertEquals(Optional.of(Ability.TRACK_OBJECTS), Ability.lookup("track-objects"));
        assertEquals(Optional.of(Ability.TRACK_OBJECTS), Ability.lookup("TRACK_OBJECTS"));
        assertEquals(Optional.of(Ability.INTER_MODAL_PERCEPTION), Ability.lookup("intermodal perception"));
        assertEquals(Optional.of(Ability.OBJECT_PERMANENCE), Ability.lookup("object permanence"));
        assertEquals(Optional.of(Ability.OBJECT_PERMANENCE), Ability.lookup("Concept of Object Permanence"));
        assertEquals(Optional.of(Ability.CONSTANCY_OF_FORM),
                Ability.lookup("Perceptual constancy - Constancy of form"));
        assertEquals(Optional.of(Ability.FEARS), Ability.lookup("Fears"));
        assertEquals(Optional.of(Ability.OBJECT_MODIFICATION), Ability.lookup("object_modification"));
        assertEquals(Optional.of(Ability.HANDLE_OBJECTS), Ability.lookup("affordance"));
    }

    @Test
    void lookupRejectsUnknownAndBlankNames() {
        assertEquals(Optional.empty(), Ability.lookup("flying"));
        assertEquals(Optional.empty(), Ability.lookup(""));
        assertEquals(Optional.empty(), Ability.lookup(null));
        assertEquals(Optional.empty(), Ability.lookup("constancy"), "ambiguous prefixes are not guessed");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> Ability.parse("flying"));
        assertTrue(e.getMessage().contains("'flying'") && e.getMessage().contains("TRACK_OBJECTS"), e.getMessage());
    }

    @Test
    void everyAbilityIsFoundByEachOfItsNames() {
        for (Ability a : Ability.values()) {
            assertEquals(Optional.of(a), Ability.lookup(a.name()));
            assertEquals(Optional.of(a), Ability.lookup(a.thesisName()));
            assertEquals(Optional.of(a), Ability.lookup(a.shortName()));
        }
    }
}
