package io.github.conaim.piaget.design;

import io.github.conaim.core.Mind;
import io.github.conaim.piaget.CatalogEntry;
import io.github.conaim.piaget.PiagetCatalog;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * An experiment designed with the six-step methodology of the thesis's Fig. 5.1 (§5.1):
 * <ol>
 *   <li>{@link #purpose()}: what it evaluates, linked to rows of the sensorimotor catalog;</li>
 *   <li>{@link #robotics()}: the robot's sensors and actuators, and what stands in for the sensors
 *       the activities call for;</li>
 *   <li>{@link #modules()}: the CONAIM modules involved;</li>
 *   <li>{@link #course()}: the temporal course, codelets and memories in cycle order;</li>
 *   <li>{@link #deployment()}: the CST mind it deploys, checked against the course;</li>
 *   <li>{@link #criteria()}: named metrics with pass conditions.</li>
 * </ol>
 *
 * <p>{@link Builder#build()} checks what needs no catalog (every module a course node belongs to is
 * declared, every device a step uses is declared and used, criteria names unique);
 * {@link #check(PiagetCatalog)} resolves the catalog links, checks that every sensor the linked
 * activities need is provided or substituted, builds the deployment and compares its graph with
 * the course. Immutable.
 */
public final class ExperimentDesign {

    private static final Pattern ID = Pattern.compile("[A-Za-z][A-Za-z0-9_-]*");

    private final String id;
    private final String title;
    private final String sources;
    private final Purpose purpose;
    private final RoboticsEquivalent robotics;
    private final List<ModuleUse> modules;
    private final TemporalCourse course;
    private final Deployment deployment;
    private final List<EvaluationCriterion> criteria;

    private ExperimentDesign(Builder b) {
        this.id = b.id;
        this.title = b.title;
        this.sources = b.sources;
        this.purpose = b.purpose;
        this.robotics = b.robotics;
        this.modules = List.copyOf(b.modules);
        this.course = b.course;
        this.deployment = b.deployment;
        this.criteria = List.copyOf(b.criteria);
    }

    /**
     * @param id the design's id, e.g. "EXP02": a letter, then letters, digits, '_' or '-'
     * @return a builder
     */
    public static Builder builder(String id) {
        return new Builder(id);
    }

    /** @return the id, e.g. "EXP02" */
    public String id() {
        return id;
    }

    /** @return a one-line title */
    public String title() {
        return title;
    }

    /** @return where in the thesis (or elsewhere) the design comes from */
    public String sources() {
        return sources;
    }

    /** @return step 1 */
    public Purpose purpose() {
        return purpose;
    }

    /** @return step 2 */
    public RoboticsEquivalent robotics() {
        return robotics;
    }

    /** @return step 3, in declaration order */
    public List<ModuleUse> modules() {
        return modules;
    }

    /** @return step 4 */
    public TemporalCourse course() {
        return course;
    }

    /** @return step 5 */
    public Deployment deployment() {
        return deployment;
    }

    /** @return step 6 */
    public List<EvaluationCriterion> criteria() {
        return criteria;
    }

    /** @return a copy of this design deploying with {@code other} */
    public ExperimentDesign withDeployment(Deployment other) {
        Builder b = toBuilder();
        b.deployment = Objects.requireNonNull(other, "deployment");
        return b.build();
    }

    /** @return whether step 5 is still the declared structure rather than real wiring */
    public boolean isDeclaredStructure() {
        return deployment instanceof DeclaredDeployment;
    }

    /** @return the graph of a freshly built deployment */
    public MindGraph graph() {
        return MindGraph.of(deployment.build());
    }

    /**
     * @param measured measured metrics by key
     * @return every criterion's outcome
     */
    public Evaluation evaluate(Map<String, Double> measured) {
        return Evaluation.of(id, criteria, measured);
    }

    /** @return the modules no codelet or memory of the course belongs to, in declaration order */
    public List<ConaimModule> modulesWithoutNode() {
        Set<ConaimModule> used = course.modules();
        return modules.stream().map(ModuleUse::module).filter(m -> !used.contains(m)).toList();
    }

    /**
     * Checks the steps that need the catalog or a built mind.
     *
     * @param catalog the catalog the purpose links into
     * @return the result, listing every problem found
     */
    public DesignCheck check(PiagetCatalog catalog) {
        List<String> problems = new ArrayList<>();
        List<CatalogEntry> rows = new ArrayList<>();
        for (CatalogLink link : purpose.activities()) {
            try {
                rows.add(link.resolve(catalog));
            } catch (DesignException e) {
                problems.add("step 1 (purpose): " + e.getMessage());
            }
        }
        Set<String> needed = new LinkedHashSet<>();
        for (CatalogEntry row : rows) {
            for (String sensor : row.sensors()) {
                needed.add(sensor);
                boolean direct = robotics.devices().stream().anyMatch(d -> d.name().equalsIgnoreCase(sensor));
                if (!direct && robotics.substitutionFor(sensor).isEmpty()) {
                    problems.add("step 2 (robotics equivalent): Table " + row.table() + " substage " + row.substage()
                            + " '" + row.activity() + "' needs sensor '" + sensor
                            + "'; no device or substitution provides it");
                }
            }
        }
        boolean allResolved = rows.size() == purpose.activities().size(); // else "needed" is incomplete
        for (SensorSubstitution s : robotics.substitutions()) {
            if (allResolved && needed.stream().noneMatch(n -> n.equalsIgnoreCase(s.catalogSensor()))) {
                problems.add("step 2 (robotics equivalent): substitutes '" + s.catalogSensor()
                        + "', which none of its catalog activities needs");
            }
        }
        CourseComparison comparison;
        try {
            Mind mind = deployment.build();
            comparison = CourseComparison.compare(course, MindGraph.of(mind));
        } catch (RuntimeException e) {
            comparison = new CourseComparison(List.of("the deployment failed to build: " + e));
        }
        comparison.differences().forEach(d -> problems.add("step 5 (deployment): " + d));
        return new DesignCheck(id, rows, problems, comparison, modulesWithoutNode());
    }

    /**
     * @param catalog the catalog
     * @return this design
     * @throws DesignException listing every problem {@link #check} finds
     */
    public ExperimentDesign requireValid(PiagetCatalog catalog) {
        DesignCheck c = check(catalog);
        if (!c.ok()) {
            throw new DesignException("design " + id, c.problems());
        }
        return this;
    }

    private Builder toBuilder() {
        Builder b = new Builder(id);
        b.title = title;
        b.sources = sources;
        b.purpose = purpose;
        b.robotics = robotics;
        b.modules.addAll(modules);
        b.course = course;
        b.deployment = deployment;
        b.criteria.addAll(criteria);
        return b;
    }

    @Override
    public String toString() {
        return "ExperimentDesign[" + id + ": " + title + "]";
    }

    /** Collects the six steps; {@link #build()} checks them. */
    public static final class Builder {
        private final String id;
        private String title = "";
        private String sources = "";
        private Purpose purpose;
        private RoboticsEquivalent robotics;
        private final List<ModuleUse> modules = new ArrayList<>();
        private TemporalCourse course;
        private Deployment deployment;
        private final List<EvaluationCriterion> criteria = new ArrayList<>();

        private Builder(String id) {
            this.id = Objects.requireNonNull(id, "id");
        }

        /** Sets the one-line title. */
        public Builder title(String text) {
            this.title = Objects.requireNonNull(text, "title");
            return this;
        }

        /** Sets where the design comes from, e.g. "thesis §7.1-7.5". */
        public Builder sources(String text) {
            this.sources = Objects.requireNonNull(text, "sources");
            return this;
        }

        /** Step 1. */
        public Builder purpose(String proposition, CatalogLink... activities) {
            this.purpose = new Purpose(proposition, List.of(activities));
            return this;
        }

        /** Step 2. */
        public Builder robotics(RoboticsEquivalent equivalent) {
            this.robotics = Objects.requireNonNull(equivalent, "robotics");
            return this;
        }

        /** Step 3: adds a module. */
        public Builder module(ConaimModule module, String role) {
            modules.add(new ModuleUse(module, role));
            return this;
        }

        /** Step 4. */
        public Builder course(TemporalCourse temporalCourse) {
            this.course = Objects.requireNonNull(temporalCourse, "course");
            return this;
        }

        /** Step 5; when not set, the declared structure of the course is used. */
        public Builder deployment(Deployment d) {
            this.deployment = Objects.requireNonNull(d, "deployment");
            return this;
        }

        /** Step 6: adds a criterion. */
        public Builder criterion(EvaluationCriterion criterion) {
            criteria.add(Objects.requireNonNull(criterion, "criterion"));
            return this;
        }

        /**
         * @return the design
         * @throws DesignException listing every problem that needs no catalog to find
         */
        public ExperimentDesign build() {
            List<String> p = new ArrayList<>();
            if (!ID.matcher(id).matches()) {
                p.add("id must be a letter followed by letters, digits, '_' or '-', got '" + id + "'");
            }
            if (title.isBlank()) {
                p.add("it needs a title");
            }
            if (purpose == null) {
                p.add("step 1 (purpose) is missing");
            }
            if (robotics == null) {
                p.add("step 2 (robotics equivalent) is missing");
            }
            if (modules.isEmpty()) {
                p.add("step 3 (CONAIM modules) declares no module");
            }
            if (course == null) {
                p.add("step 4 (temporal course) is missing");
            }
            if (criteria.isEmpty()) {
                p.add("step 6 (evaluation) declares no criterion");
            }
            Set<ConaimModule> declared = new HashSet<>();
            for (ModuleUse m : modules) {
                if (!declared.add(m.module())) {
                    p.add("step 3 (CONAIM modules): " + m.module() + " is declared twice");
                }
            }
            if (course != null) {
                for (CourseStep s : course.steps()) {
                    if (!declared.contains(s.module())) {
                        p.add("step 4 (temporal course): codelet '" + s.codelet() + "' belongs to module " + s.module()
                                + ", which step 3 does not declare");
                    }
                }
                for (DeclaredMemory m : course.memories()) {
                    if (!declared.contains(m.module())) {
                        p.add("step 4 (temporal course): memory '" + m.name() + "' belongs to module " + m.module()
                                + ", which step 3 does not declare");
                    }
                }
            }
            if (robotics != null) {
                checkDevices(p);
            }
            Set<String> names = new HashSet<>();
            for (EvaluationCriterion c : criteria) {
                if (!names.add(c.name())) {
                    p.add("step 6 (evaluation): criterion '" + c.name() + "' is declared twice");
                }
            }
            if (!p.isEmpty()) {
                throw new DesignException("design " + id, p);
            }
            if (deployment == null) {
                deployment = new DeclaredDeployment(course, "its temporal course");
            }
            return new ExperimentDesign(this);
        }

        /** Adds to {@code p} the problems of step 2's devices: stand-ins that are not sensors, devices no step uses. */
        private void checkDevices(List<String> p) {
            for (SensorSubstitution s : robotics.substitutions()) {
                s.standIn().ifPresent(d -> {
                    var dev = robotics.device(d);
                    if (dev.isEmpty()) {
                        p.add("step 2 (robotics equivalent): '" + s.catalogSensor() + "' is substituted by device '"
                                + d + "', which is not declared");
                    } else if (dev.get().kind() != Device.Kind.SENSOR) {
                        p.add("step 2 (robotics equivalent): '" + s.catalogSensor() + "' is substituted by '" + d
                                + "', which is an actuator");
                    }
                });
            }
            if (course != null) {
                Set<String> used = course.devices();
                for (String d : used) {
                    if (robotics.device(d).isEmpty()) {
                        p.add("step 4 (temporal course): a step uses device '" + d + "', which step 2 does not declare");
                    }
                }
                for (Device d : robotics.devices()) {
                    if (!used.contains(d.name())) {
                        p.add("step 2 (robotics equivalent): device '" + d.name() + "' is declared but no step uses it");
                    }
                }
            }
        }
    }
}
