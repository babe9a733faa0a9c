package io.github.conaim.learning;

/** Told by a {@link LearnerCodelet} when its episodes begin and end (e.g. to drop latched targets). */
public interface EpisodeListener {

    /** @param episode the episode that begins, 0-based */
    void episodeStarted(int episode);

    /**
     * @param episode the episode that ended
     * @param terminal true when it ended in a collision, false when it was truncated
     */
    default void episodeEnded(int episode, boolean terminal) {
    }
}
