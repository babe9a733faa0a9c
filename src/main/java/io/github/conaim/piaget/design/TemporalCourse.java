package io.github.conaim.piaget.design;

import io.github.conaim.core.CyclePhase;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

/**
 * Step 4 of Fig. 5.1, "Define the temporary course": the memories of one cognitive cycle and the
 * codelets that run, in the order a stepped {@link io.github.conaim.core.Mind} runs them (phase by
 * phase, {@link CyclePhase}), each reading and writing named memories.
 *
 * <p>Validated on construction: codelet and memory names unique; phases in cycle order; every
 * memory a step names is declared and every declared memory is used; a <em>given</em> memory is
 * never written and every other memory is written by some step. A step may read a memory that a
 * later step writes: it then reads the previous cycle's value, as the salience map codelet reads the
 * attentional map (SPEC §5).
 */
public final class TemporalCourse {

    private final List<DeclaredMemory> memories;
    private final List<CourseStep> steps;

    private TemporalCourse(List<DeclaredMemory> memories, List<CourseStep> steps) {
        this.memories = List.copyOf(memories);
        this.steps = List.copyOf(steps);
        List<String> problems = problems(this.memories, this.steps);
        if (!problems.isEmpty()) {
            throw new DesignException("temporal course", problems);
        }
    }

    /** @return a builder for a course */
    public static Builder builder() {
        return new Builder();
    }

    /** @return the memories, in declaration order */
    public List<DeclaredMemory> memories() {
        return memories;
    }

    /** @return the steps, in cycle order */
    public List<CourseStep> steps() {
        return steps;
    }

    /** @return the memory of that name, if declared */
    public Optional<DeclaredMemory> memory(String name) {
        return memories.stream().filter(m -> m.name().equals(name)).findFirst();
    }

    /** @return the step of that codelet, if any */
    public Optional<CourseStep> step(String codelet) {
        return steps.stream().filter(s -> s.codelet().equals(codelet)).findFirst();
    }

    /** @return the codelet names in cycle order */
    public List<String> codelets() {
        return steps.stream().map(CourseStep::codelet).toList();
    }

    /** @return the modules of the steps and memories, in order of first appearance */
    public Set<ConaimModule> modules() {
        Set<ConaimModule> out = new LinkedHashSet<>();
        steps.forEach(s -> out.add(s.module()));
        memories.forEach(m -> out.add(m.module()));
        return out;
    }

    /** @return the device names the steps use, in order of first appearance */
    public Set<String> devices() {
        Set<String> out = new LinkedHashSet<>();
        steps.forEach(s -> out.addAll(s.devices()));
        return out;
    }

    /** @return the steps grouped by phase, in cycle order (phases without steps left out) */
    public Map<CyclePhase, List<CourseStep>> byPhase() {
        Map<CyclePhase, List<CourseStep>> out = new LinkedHashMap<>();
        steps.forEach(s -> out.computeIfAbsent(s.phase(), p -> new ArrayList<>()).add(s));
        return out;
    }

    private static List<String> problems(List<DeclaredMemory> memories, List<CourseStep> steps) {
        List<String> p = new ArrayList<>();
        if (steps.isEmpty()) {
            p.add("it has no steps");
        }
        Map<String, DeclaredMemory> byName = new LinkedHashMap<>();
        for (DeclaredMemory m : memories) {
            if (byName.put(m.name(), m) != null) {
                p.add("memory '" + m.name() + "' is declared twice");
            }
        }
        Set<String> codelets = new HashSet<>();
        Set<String> used = new HashSet<>();
        Set<String> written = new HashSet<>();
        CyclePhase last = null;
        for (CourseStep s : steps) {
            if (!codelets.add(s.codelet())) {
                p.add("codelet '" + s.codelet() + "' appears in two steps");
            }
            if (last != null && s.phase().compareTo(last) < 0) {
                p.add("codelet '" + s.codelet() + "' is in phase " + s.phase() + " after a step in phase " + last
                        + "; list the steps in cycle order");
            }
            last = s.phase();
            checkNames(p, s, "reads", s.reads(), byName, used);
            checkNames(p, s, "writes", s.writes(), byName, used);
            checkNames(p, s, "broadcasts to", s.broadcasts(), byName, used);
            written.addAll(s.writes());
            written.addAll(s.broadcasts());
            Set<String> seen = new HashSet<>();
            for (String d : s.devices()) {
                if (!seen.add(d)) {
                    p.add("codelet '" + s.codelet() + "' names device '" + d + "' twice");
                }
            }
        }
        for (DeclaredMemory m : memories) {
            if (!used.contains(m.name())) {
                p.add("memory '" + m.name() + "' is declared but no step reads or writes it");
            }
            if (m.given() && written.contains(m.name())) {
                p.add("memory '" + m.name() + "' is declared given but a codelet writes it");
            }
            if (!m.given() && !written.contains(m.name()) && used.contains(m.name())) {
                p.add("memory '" + m.name() + "' is read but no codelet writes it; declare it given if it is set at deployment");
            }
        }
        return p;
    }

    private static void checkNames(List<String> p, CourseStep s, String verb, List<String> names,
            Map<String, DeclaredMemory> declared, Set<String> used) {
        Set<String> seen = new HashSet<>();
        for (String n : names) {
            if (!seen.add(n)) {
                p.add("codelet '" + s.codelet() + "' " + verb + " '" + n + "' twice");
            }
            if (!declared.containsKey(n)) {
                p.add("codelet '" + s.codelet() + "' " + verb + " '" + n + "', which is not a declared memory");
            }
            used.add(n);
        }
    }

    /** Collects memories and steps; {@link #build()} validates them. */
    public static final class Builder {
        private final List<DeclaredMemory> memories = new ArrayList<>();
        private final List<CourseStep> steps = new ArrayList<>();

        private Builder() {
        }

        /** Declares a memory object written during the cycle. */
        public Builder memory(String name, ConaimModule module) {
            memories.add(new DeclaredMemory(name, MemoryKind.OBJECT, module, false));
            return this;
        }

        /** Declares a memory object set at deployment and only read. */
        public Builder given(String name, ConaimModule module) {
            memories.add(new DeclaredMemory(name, MemoryKind.OBJECT, module, true));
            return this;
        }

        /** Declares a memory container written during the cycle. */
        public Builder container(String name, ConaimModule module) {
            memories.add(new DeclaredMemory(name, MemoryKind.CONTAINER, module, false));
            return this;
        }

        /** Adds a declared memory. */
        public Builder memory(DeclaredMemory memory) {
            memories.add(memory);
            return this;
        }

        /** Appends a step; steps must come in cycle order. */
        public Builder step(CourseStep step) {
            steps.add(step);
            return this;
        }

        /**
         * @return the course
         * @throws DesignException listing every inconsistency
         */
        public TemporalCourse build() {
            return new TemporalCourse(memories, steps);
        }
    }
}
