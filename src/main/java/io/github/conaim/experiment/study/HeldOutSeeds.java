package io.github.conaim.experiment.study;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import java.util.SplittableRandom;

/**
 * The seeds that committed designs hold out for confirmation. A held-out set serves once: a
 * design that names a seed another committed design holds out is refused, unless it declares
 * itself a replication ({@code "replication": true}) or is a registered design itself, with its
 * registered seeds (the earlier held-out designs, registered after they ran). The register is
 * the resource {@value #RESOURCE} beside this class, one entry per committed held-out design.
 *
 * @param designs the register's entries
 */
public record HeldOutSeeds(List<Entry> designs) {

    /** The register's resource, next to this class. */
    public static final String RESOURCE = "held-out-seeds.json";

    /**
     * One committed held-out design.
     *
     * @param name  the design's name
     * @param file  its file in the project, for people
     * @param seeds the seeds it holds out
     */
    public record Entry(String name, String file, List<Long> seeds) {
        /** Copies the seeds. */
        public Entry {
            seeds = List.copyOf(seeds);
        }
    }

    /** Copies the entries. */
    public HeldOutSeeds {
        designs = List.copyOf(designs);
    }

    /** @return the committed register */
    public static HeldOutSeeds committed() {
        try (InputStream in = HeldOutSeeds.class.getResourceAsStream(RESOURCE)) {
            if (in == null) {
                throw new IllegalStateException("the register " + RESOURCE + " is missing from the jar");
            }
            JsonNode root = new ObjectMapper().readTree(in);
            List<Entry> out = new ArrayList<>();
            for (JsonNode d : root.get("designs")) {
                List<Long> seeds = new ArrayList<>();
                d.get("seeds").forEach(s -> seeds.add(s.asLong()));
                out.add(new Entry(d.get("name").asText(), d.get("file").asText(), seeds));
            }
            return new HeldOutSeeds(out);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the register " + RESOURCE, e);
        }
    }

    /**
     * @param source      names the design in the error
     * @param name        the design's name
     * @param seeds       its seeds
     * @param replication whether it declares itself a replication
     * @throws IllegalArgumentException naming the first seed another design holds out, and that design
     */
    public void check(String source, String name, List<Long> seeds, boolean replication) {
        if (replication || designs.stream().anyMatch(e -> e.name().equals(name) && e.seeds().equals(seeds))) {
            return; // a replication, or a committed held-out design itself (run before the register existed)
        }
        for (long s : seeds) {
            for (Entry e : designs) {
                if (!e.name().equals(name) && e.seeds().contains(s)) {
                    throw new IllegalArgumentException(source + ": seed " + s + " is held out by design '" + e.name()
                            + "' (" + e.file() + "); a held-out set serves once: choose other seeds, or declare the"
                            + " design a replication (\"replication\": true)");
                }
            }
        }
    }

    /**
     * The rule that draws a held-out set: {@code n} distinct seeds drawn one by one with
     * {@code new SplittableRandom(ruleSeed).nextLong(low, high)}, each skipped when excluded or
     * already drawn, in the order drawn.
     *
     * @param ruleSeed the rule's generator seed
     * @param n        how many seeds, positive
     * @param low      the smallest seed allowed
     * @param high     one past the largest
     * @param excluded seeds never to draw (those earlier designs named)
     * @return the seeds, in the order drawn
     * @throws IllegalArgumentException when the range cannot hold {@code n} seeds
     */
    public static List<Long> draw(long ruleSeed, int n, long low, long high, Set<Long> excluded) {
        if (n <= 0 || high - low < n + excluded.size()) {
            throw new IllegalArgumentException("cannot draw " + n + " seeds from [" + low + ", " + high + ") less "
                    + excluded.size() + " excluded");
        }
        SplittableRandom r = new SplittableRandom(ruleSeed);
        Set<Long> out = new LinkedHashSet<>();
        while (out.size() < n) {
            long s = r.nextLong(low, high);
            if (!excluded.contains(s)) {
                out.add(s);
            }
        }
        return List.copyOf(out);
    }
}
