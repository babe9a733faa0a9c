package io.github.conaim.piaget.design;

import io.github.conaim.core.CyclePhase;
import java.util.List;
import java.util.Objects;

/**
 * One step of a temporal course (step 4 of Fig. 5.1): in a cycle phase, codelet X reads memories A,
 * B and writes C, for a CONAIM module, possibly touching the robot's devices. Immutable; build it
 * with {@link #of} and the {@code reads}/{@code writes}/... copies:
 *
 * <pre>{@code
 * CourseStep.of(CyclePhase.PERCEPTION, "Sonar Buffer Generator Codelet", ConaimModule.SENSORY_MEMORY)
 *         .reads("SonarMO").writes("SonarBufferMO")
 * }</pre>
 *
 * @param phase      where in the cycle the codelet runs
 * @param codelet    the codelet's name, unique in the course
 * @param module     the CONAIM module the codelet implements
 * @param reads      the memories it reads (its inputs)
 * @param writes     the memories it writes (its outputs)
 * @param broadcasts the memories it broadcasts to
 * @param devices    the robot's devices it reads or drives, by {@link Device#name()}
 * @param note       what it does, in a few words; may be empty
 */
public record CourseStep(CyclePhase phase, String codelet, ConaimModule module, List<String> reads,
        List<String> writes, List<String> broadcasts, List<String> devices, String note) {

    /** Checks the parts and copies the lists. */
    public CourseStep {
        Objects.requireNonNull(phase, "phase");
        Objects.requireNonNull(codelet, "codelet");
        Objects.requireNonNull(module, "module");
        Objects.requireNonNull(note, "note");
        reads = List.copyOf(reads);
        writes = List.copyOf(writes);
        broadcasts = List.copyOf(broadcasts);
        devices = List.copyOf(devices);
        if (codelet.isBlank()) {
            throw new IllegalArgumentException("a course step needs a codelet name");
        }
    }

    /** @return a step of {@code codelet} in {@code phase} that reads and writes nothing yet */
    public static CourseStep of(CyclePhase phase, String codelet, ConaimModule module) {
        return new CourseStep(phase, codelet, module, List.of(), List.of(), List.of(), List.of(), "");
    }

    /** @return a copy that also reads these memories */
    public CourseStep reads(String... memories) {
        return new CourseStep(phase, codelet, module, concat(reads, memories), writes, broadcasts, devices, note);
    }

    /** @return a copy that also writes these memories */
    public CourseStep writes(String... memories) {
        return new CourseStep(phase, codelet, module, reads, concat(writes, memories), broadcasts, devices, note);
    }

    /** @return a copy that also broadcasts to these memories */
    public CourseStep broadcasts(String... memories) {
        return new CourseStep(phase, codelet, module, reads, writes, concat(broadcasts, memories), devices, note);
    }

    /** @return a copy that also uses these devices */
    public CourseStep devices(String... names) {
        return new CourseStep(phase, codelet, module, reads, writes, broadcasts, concat(devices, names), note);
    }

    /** @return a copy with this note */
    public CourseStep note(String text) {
        return new CourseStep(phase, codelet, module, reads, writes, broadcasts, devices, text);
    }

    /** @return "codelet X reads A, B writes C" */
    public String sentence() {
        StringBuilder sb = new StringBuilder(codelet);
        sb.append(reads.isEmpty() ? " reads nothing" : " reads " + String.join(", ", reads));
        sb.append(writes.isEmpty() ? ", writes nothing" : ", writes " + String.join(", ", writes));
        if (!broadcasts.isEmpty()) {
            sb.append(", broadcasts to ").append(String.join(", ", broadcasts));
        }
        return sb.toString();
    }

    private static List<String> concat(List<String> a, String[] b) {
        List<String> out = new java.util.ArrayList<>(a);
        for (String s : b) {
            out.add(Objects.requireNonNull(s, "memory or device name"));
        }
        return out;
    }
}
