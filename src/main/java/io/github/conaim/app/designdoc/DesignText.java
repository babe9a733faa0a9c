package io.github.conaim.app.designdoc;

import io.github.conaim.piaget.design.*;

import io.github.conaim.core.CyclePhase;
import io.github.conaim.piaget.CatalogEntry;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.stream.Collectors;

/** Renders a design's six steps as plain text for the terminal, wrapped at 100 columns. */
public final class DesignText {

    private static final int WIDTH = 100;

    private DesignText() {
    }

    /**
     * @param d     the design
     * @param check its check against the catalog (for the resolved rows and the problems)
     * @return the text, ending with a newline
     */
    public static String render(ExperimentDesign d, DesignCheck check) {
        StringBuilder sb = new StringBuilder();
        sb.append(d.id()).append(": ").append(d.title()).append('\n');
        if (!d.sources().isBlank()) {
            sb.append("Sources: ").append(d.sources()).append('\n');
        }

        purpose(sb, d, check);
        robotics(sb, d);
        modules(sb, d, check);
        course(sb, d);
        sb.append("\n5. Deployment\n");
        para(sb, "   ", d.deployment().description());
        CourseComparison cmp = check.deployment();
        para(sb, "   ", "Built mind " + (cmp.matches() ? "matches" : "does NOT match") + " the temporal course"
                + (cmp.matches() ? " (same codelets, order, phases, memories and edges)." : ":"));
        cmp.differences().forEach(x -> para(sb, "   - ", x));
        para(sb, "   ", "Graph: scripts/conaim design " + d.id() + " --format dot, or --png FILE");

        sb.append("\n6. Evaluation criteria\n");
        for (EvaluationCriterion c : d.criteria()) {
            para(sb, "   - ", c.name() + ": " + c.condition());
            para(sb, "     ", c.description());
        }

        sb.append('\n');
        if (check.ok()) {
            sb.append("Check: ok (catalog links resolve, every catalog sensor is provided or stood in for, the deployed"
                    + " mind matches the course)\n");
        } else {
            sb.append("Check: ").append(check.problems().size()).append(" problem(s)\n");
            check.problems().forEach(p -> para(sb, "   - ", p));
        }
        return sb.toString();
    }

    private static void purpose(StringBuilder sb, ExperimentDesign d, DesignCheck check) {
        sb.append("\n1. Purpose\n");
        para(sb, "   ", d.purpose().proposition());
        sb.append("   Catalog activities:\n");
        for (int i = 0; i < d.purpose().activities().size(); i++) {
            CatalogLink link = d.purpose().activities().get(i);
            CatalogEntry row = find(check, link);
            if (row == null) {
                para(sb, "   - ", link + " (does not resolve)");
                continue;
            }
            para(sb, "   - ", "Table " + row.table() + " (" + row.ability().thesisName() + "), substage " + row.substage()
                    + ": " + row.activity());
            para(sb, "     ", "expected: " + row.expectedResult());
            para(sb, "     ", "sensors: " + String.join(", ", row.sensors()));
        }
    }

    private static void robotics(StringBuilder sb, ExperimentDesign d) {
        RoboticsEquivalent r = d.robotics();
        sb.append("\n2. Robotics equivalent\n");
        para(sb, "   ", "Environment: " + r.environment());
        sb.append("   Sensors:\n");
        r.sensors().forEach(dev -> para(sb, "   - ", dev.name() + ": " + dev.description()));
        sb.append("   Actuators:\n");
        r.actuators().forEach(dev -> para(sb, "   - ", dev.name() + ": " + dev.description()));
        if (!r.substitutions().isEmpty()) {
            sb.append("   Catalog sensors stood in for:\n");
            for (SensorSubstitution s : r.substitutions()) {
                para(sb, "   - ", s.catalogSensor() + " -> " + s.standIn().orElse("not provided") + ": " + s.reason());
            }
        }
    }

    private static void modules(StringBuilder sb, ExperimentDesign d, DesignCheck check) {
        sb.append("\n3. CONAIM modules\n");
        for (ModuleUse m : d.modules()) {
            para(sb, "   - ", m.module().thesisName() + " [" + m.module().subsystem().name().toLowerCase() + "]: " + m.role());
        }
        List<ConaimModule> without = check.modulesWithoutNode();
        if (!without.isEmpty()) {
            para(sb, "   ", "(no codelet or memory of their own: " + without.stream().map(ConaimModule::thesisName)
                    .collect(Collectors.joining(", ")) + ")");
        }
    }

    private static void course(StringBuilder sb, ExperimentDesign d) {
        sb.append("\n4. Temporal course (one cognitive cycle, in this order)\n");
        int n = 1;
        for (Map.Entry<CyclePhase, List<CourseStep>> e : d.course().byPhase().entrySet()) {
            sb.append("   ").append(e.getKey()).append('\n');
            for (CourseStep s : e.getValue()) {
                String devices = s.devices().isEmpty() ? "" : " [" + String.join(", ", s.devices()) + "]";
                para(sb, String.format("   %2d. ", n++), s.sentence() + devices + (s.note().isBlank() ? "" : "; " + s.note()));
            }
        }
        List<String> mems = new ArrayList<>();
        for (DeclaredMemory m : d.course().memories()) {
            mems.add(m.name() + " (" + (m.kind() == MemoryKind.CONTAINER ? "container" : "object")
                    + (m.given() ? ", given" : "") + ")");
        }
        para(sb, "   ", "Memories: " + String.join(", ", mems));
    }

    private static CatalogEntry find(DesignCheck check, CatalogLink link) {
        return check.activities().stream().filter(e -> e.table().equals(link.table()) && e.substage() == link.substage()
                && e.activity().trim().equalsIgnoreCase(link.activity().trim())
                && (link.expectedResult() == null
                        || e.expectedResult().trim().equalsIgnoreCase(link.expectedResult().trim())))
                .findFirst().orElse(null);
    }

    /** Appends text wrapped at {@link #WIDTH}, the first line after {@code lead}, the rest indented to match. */
    static void para(StringBuilder sb, String lead, String text) {
        String indent = " ".repeat(lead.length());
        StringBuilder line = new StringBuilder(lead);
        boolean empty = true;
        for (String word : text.split("\\s+")) {
            if (!empty && line.length() + 1 + word.length() > WIDTH) {
                sb.append(line).append('\n');
                line.setLength(0);
                line.append(indent);
                empty = true;
            }
            if (!empty) {
                line.append(' ');
            }
            line.append(word);
            empty = false;
        }
        sb.append(line).append('\n');
    }
}
