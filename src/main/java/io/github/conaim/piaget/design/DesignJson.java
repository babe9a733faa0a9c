package io.github.conaim.piaget.design;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import io.github.conaim.piaget.CatalogEntry;

/**
 * A design as one JSON object: the six steps ({@code purpose}, {@code robotics}, {@code modules},
 * {@code course}, {@code deployment} with its {@code graph}, {@code criteria}) and the
 * {@code check}.
 */
public final class DesignJson {

    private static final ObjectMapper MAPPER = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private DesignJson() {
    }

    /**
     * @param d     the design
     * @param check its check
     * @param graph the graph of its deployment
     * @return the JSON tree
     */
    public static ObjectNode tree(ExperimentDesign d, DesignCheck check, MindGraph graph) {
        ObjectNode root = MAPPER.createObjectNode();
        root.put("id", d.id());
        root.put("title", d.title());
        root.put("sources", d.sources());

        purpose(root, d, check);
        robotics(root, d);
        modulesAndCourse(root, d);
        deployment(root, d, check, graph);
        criteria(root, d);
        ObjectNode ch = root.putObject("check");
        ch.put("ok", check.ok());
        check.problems().forEach(ch.putArray("problems")::add);
        return root;
    }

    private static void purpose(ObjectNode root, ExperimentDesign d, DesignCheck check) {
        ObjectNode purpose = root.putObject("purpose");
        purpose.put("proposition", d.purpose().proposition());
        ArrayNode acts = purpose.putArray("activities");
        for (CatalogEntry e : check.activities()) {
            ObjectNode a = acts.addObject();
            a.put("table", e.table());
            a.put("ability", e.ability().thesisName());
            a.put("substage", e.substage());
            a.put("activity", e.activity());
            a.put("expectedResult", e.expectedResult());
            ArrayNode sensors = a.putArray("sensors");
            e.sensors().forEach(sensors::add);
        }
    }

    private static void robotics(ObjectNode root, ExperimentDesign d) {
        ObjectNode robotics = root.putObject("robotics");
        robotics.put("environment", d.robotics().environment());
        ArrayNode devices = robotics.putArray("devices");
        for (Device dev : d.robotics().devices()) {
            devices.addObject().put("name", dev.name()).put("kind", dev.kind().name()).put("description", dev.description());
        }
        ArrayNode subs = robotics.putArray("substitutions");
        for (SensorSubstitution s : d.robotics().substitutions()) {
            ObjectNode o = subs.addObject().put("catalogSensor", s.catalogSensor());
            if (s.device() == null) {
                o.putNull("device");
            } else {
                o.put("device", s.device());
            }
            o.put("reason", s.reason());
        }
    }

    private static void modulesAndCourse(ObjectNode root, ExperimentDesign d) {
        ArrayNode modules = root.putArray("modules");
        for (ModuleUse m : d.modules()) {
            modules.addObject().put("module", m.module().name()).put("thesisName", m.module().thesisName())
                    .put("subsystem", m.module().subsystem().name()).put("role", m.role());
        }

        ObjectNode course = root.putObject("course");
        ArrayNode mems = course.putArray("memories");
        for (DeclaredMemory m : d.course().memories()) {
            mems.addObject().put("name", m.name()).put("kind", m.kind().name()).put("module", m.module().name())
                    .put("given", m.given());
        }
        ArrayNode steps = course.putArray("steps");
        for (CourseStep s : d.course().steps()) {
            ObjectNode o = steps.addObject().put("phase", s.phase().name()).put("codelet", s.codelet())
                    .put("module", s.module().name());
            s.reads().forEach(o.putArray("reads")::add);
            s.writes().forEach(o.putArray("writes")::add);
            s.broadcasts().forEach(o.putArray("broadcasts")::add);
            s.devices().forEach(o.putArray("devices")::add);
            o.put("note", s.note());
        }
    }

    private static void deployment(ObjectNode root, ExperimentDesign d, DesignCheck check, MindGraph graph) {
        ObjectNode deployment = root.putObject("deployment");
        deployment.put("description", d.deployment().description());
        deployment.put("declaredStructure", d.isDeclaredStructure());
        deployment.put("matchesCourse", check.deployment().matches());
        check.deployment().differences().forEach(deployment.putArray("differences")::add);
        ObjectNode g = deployment.putObject("graph");
        ArrayNode codelets = g.putArray("codelets");
        for (MindGraph.Node n : graph.codelets()) {
            ObjectNode o = codelets.addObject().put("id", n.id()).put("name", n.name());
            if (n.phase() == null) {
                o.putNull("phase");
            } else {
                o.put("phase", n.phase().name());
            }
        }
        ArrayNode memories = g.putArray("memories");
        for (MindGraph.Node n : graph.memories()) {
            memories.addObject().put("id", n.id()).put("name", n.name()).put("kind", n.kind().name());
        }
        ArrayNode edges = g.putArray("edges");
        for (MindGraph.Edge e : graph.edges()) {
            edges.addObject().put("from", e.from()).put("to", e.to()).put("kind", e.kind().name())
                    .put("previousCycle", graph.readsPreviousCycle(e));
        }
    }

    private static void criteria(ObjectNode root, ExperimentDesign d) {
        ArrayNode criteria = root.putArray("criteria");
        for (EvaluationCriterion c : d.criteria()) {
            ObjectNode o = criteria.addObject().put("name", c.name()).put("metric", c.metric())
                    .put("comparison", c.comparison().name());
            if (c.threshold() != null) {
                o.put("threshold", c.threshold());
                o.putNull("referenceMetric");
            } else {
                o.putNull("threshold");
                o.put("referenceMetric", c.referenceMetric());
            }
            o.put("condition", c.condition()).put("description", c.description());
        }
    }

    /** @return {@link #tree} as indented JSON text */
    public static String render(ExperimentDesign d, DesignCheck check, MindGraph graph) {
        try {
            return MAPPER.writeValueAsString(tree(d, check, graph));
        } catch (com.fasterxml.jackson.core.JsonProcessingException e) {
            throw new IllegalStateException("cannot write design " + d.id() + " as JSON", e);
        }
    }
}
