package io.github.conaim.sim.scene;

import java.util.List;

/**
 * The stimulus elements of a scene: moving objects, touch sources and sound sources.
 * All optional; the three thesis scenes have none.
 *
 * @param movers  moving objects
 * @param touches touch sources
 * @param sounds  sound sources
 */
public record Stimuli(List<MovingObject> movers, List<TouchSource> touches, List<SoundSource> sounds) {

    /** No stimuli. */
    public static final Stimuli NONE = new Stimuli(List.of(), List.of(), List.of());

    /** Keeps unmodifiable copies. */
    public Stimuli {
        movers = List.copyOf(movers);
        touches = List.copyOf(touches);
        sounds = List.copyOf(sounds);
    }

    /** @return true if there is no stimulus element */
    public boolean isEmpty() {
        return movers.isEmpty() && touches.isEmpty() && sounds.isEmpty();
    }
}
