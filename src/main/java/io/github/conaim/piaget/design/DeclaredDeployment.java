package io.github.conaim.piaget.design;

import io.github.conaim.core.Memory;
import io.github.conaim.core.Mind;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;

/**
 * The <em>declared structure</em> of a temporal course as a real {@link Mind}: one
 * {@link DeclaredCodelet} per step, inserted in its phase, with the course's memories wired as its
 * inputs, outputs and broadcasts. Nothing runs inside (every proc is empty): this shows and checks
 * the shape of the thesis's Figs. 6.7 and 7.2, not their behaviour. The experiment package swaps in
 * the real wiring through {@link DesignRegistry}.
 */
public final class DeclaredDeployment implements Deployment {

    private final TemporalCourse course;
    private final String figure;

    /**
     * @param course the course to build
     * @param figure which thesis figure the course follows, for the description, e.g. "Fig. 7.2"
     */
    public DeclaredDeployment(TemporalCourse course, String figure) {
        this.course = Objects.requireNonNull(course, "course");
        this.figure = Objects.requireNonNull(figure, "figure");
    }

    /** @return the course it builds */
    public TemporalCourse course() {
        return course;
    }

    @Override
    public Mind build() {
        Mind mind = Mind.stepped(Mind.DEFAULT_CYCLE_PERIOD_MS);
        Map<String, Memory> memories = new LinkedHashMap<>();
        for (DeclaredMemory m : course.memories()) {
            memories.put(m.name(), m.kind() == MemoryKind.CONTAINER
                    ? mind.createMemoryContainer(m.name())
                    : mind.createMemoryObject(m.name()));
        }
        for (CourseStep s : course.steps()) {
            DeclaredCodelet c = new DeclaredCodelet(s.codelet(), s.phase(), s.module());
            s.reads().forEach(n -> c.addInput(memories.get(n)));
            s.writes().forEach(n -> c.addOutput(memories.get(n)));
            s.broadcasts().forEach(n -> c.addBroadcast(memories.get(n)));
            mind.insertCodelet(c, s.phase());
        }
        return mind;
    }

    @Override
    public String description() {
        return "declared structure of " + figure + " (DeclaredCodelets with empty procs, wired as the"
                + " temporal course; a DeploymentProvider can put the real wiring in its place)";
    }
}
