package io.github.conaim.app.report;

import io.github.conaim.attention.Winner;
import io.github.conaim.attention.pioneer.AttentionParameters;
import io.github.conaim.experiment.validation.TopDownValidation;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * The top-down section of the validation report and its part of {@code summary.json}: every
 * number comes from a {@link TopDownValidation}.
 */
final class TopDownMarkdown {

    /** The fixed-readings weights the report's table shows (the figure shows them all). */
    static final double[] TABLE_WEIGHTS = {0, 0.5, 0.9, 1.0, 1.5, 2.0, 3.0};

    private TopDownMarkdown() {
    }

    static Map<String, Object> json(TopDownValidation v) {
        Map<String, Object> o = new LinkedHashMap<>();
        o.put("goalSequence", TopDownValidation.GOAL_SEQUENCE);
        o.put("goalHoldMs", TopDownValidation.GOAL_HOLD_MS);
        o.put("goalWeight", TopDownValidation.GOAL_WEIGHT);
        List<Object> goals = new ArrayList<>();
        for (TopDownValidation.GoalRun r : v.goalRuns()) {
            Map<String, Object> g = new LinkedHashMap<>();
            g.put("ior", r.ior());
            g.put("cycles", r.cycles().size());
            g.put("cyclesAtGoal", r.atGoal());
            g.put("cyclesBeforeReachingANewGoal", r.lagCycles());
            g.put("recordedWinners", r.recorded());
            g.put("endogenousWinners", r.endogenous());
            goals.add(g);
        }
        o.put("noStimulus", goals);
        o.put("stimulusDirection", TopDownValidation.STIMULUS);
        o.put("fixedGoal", TopDownValidation.FIXED_GOAL);
        o.put("margin", TopDownValidation.MARGIN);
        o.put("fixedRunMs", TopDownValidation.FIXED_RUN_MS);
        o.put("fixedIorOff", points(v.fixedSweep(false)));
        o.put("fixedIorOn", points(v.fixedSweep(true)));
        o.put("scene", v.sceneName());
        o.put("sceneGoal", TopDownValidation.SCENE_GOAL);
        o.put("sceneSeconds", v.sceneSeconds());
        o.put("sceneIorOn", points(v.sceneSweep()));
        return o;
    }

    private static List<Object> points(List<TopDownValidation.Point> ps) {
        List<Object> l = new ArrayList<>();
        for (TopDownValidation.Point p : ps) {
            Map<String, Object> o = new LinkedHashMap<>();
            o.put("weight", p.weight());
            o.put("cycles", p.cycles());
            o.put("cyclesAtGoal", p.atGoal());
            if (p.atStimulus() >= 0) {
                o.put("cyclesAtStimulus", p.atStimulus());
            }
            o.put("recordedWinners", p.recorded());
            o.put("endogenousWinners", p.endogenous());
            o.put("firstWinner", p.first() == null ? null : p.first().name());
            l.add(o);
        }
        return l;
    }

    static String section(TopDownValidation v, String goalFigure, String weightFigure) {
        StringBuilder md = new StringBuilder();
        md.append("## The top-down map (beyond the thesis)\n\n");
        md.append("The pathway's top-down map (`TopDownParameters`, off in every thesis run: the thesis's Chapter 8"
                + " asks for \"a Top-down mechanism that would act in the absence of salient stimuli\") validated in the"
                + " same way, measured by `io.github.conaim.app.report.TopDownValidation` and run by the same command: a"
                + " goal memory weights the 8 directions (1 towards the goal, 0 elsewhere), and that map joins the combined"
                + " map with weight w beside F1 and F2 (weights 1). A winner is ENDOGENOUS when the salience map without the"
                + " top-down term would have chosen another winner (or none), else EXOGENOUS. Two claims: **(a)** with no"
                + " salient stimulus the winner follows the goal; **(b)** with a salient stimulus bottom-up wins unless the"
                + " top-down weight is raised.\n\n");
        md.append("| measurement | setup |\n|---|---|\n");
        md.append(String.format(Locale.ROOT, "| (a) no stimulus | fixed uniform readings (sonar 1 m, saturated; laser"
                + " 10 m), so F1 = 1 and F2 = 0 in every direction from the second cycle; the goal moves through"
                + " directions %s, each held %.0f s; w = %s; IOR on (SPEC §5) and the no-IOR control |\n",
                joined(TopDownValidation.GOAL_SEQUENCE), TopDownValidation.GOAL_HOLD_MS / 1000.0,
                num(TopDownValidation.GOAL_WEIGHT, 2)));
        md.append(String.format(Locale.ROOT, "| (b) fixed readings | the same readings with one salient laser ray (0 m,"
                + " in direction %d's slice): C[%d] = 1 + 179/180, C[%d] = 1 + 1/180 + w, so the goal (direction %d)"
                + " outweighs the stimulus when w > 178/180 = %.3f; w from 0 to 3 by 0.1, %.0f s each, IOR on and"
                + " off |\n", TopDownValidation.STIMULUS, TopDownValidation.STIMULUS, TopDownValidation.FIXED_GOAL,
                TopDownValidation.FIXED_GOAL, TopDownValidation.MARGIN, TopDownValidation.FIXED_RUN_MS / 1000.0));
        md.append(String.format(Locale.ROOT, "| (b) %s scene | the §6.6 run above (walls, objects, the Braitenberg"
                + " robot; AGREEMENT; IOR on) with the goal at direction %d (%s°, where bottom-up alone rarely looks);"
                + " w = %s, %s s each |\n\n", v.sceneName(), TopDownValidation.SCENE_GOAL,
                num(io.github.conaim.robot.SonarHeadings.degrees()[TopDownValidation.SCENE_GOAL], 0),
                weights(TopDownValidation.sceneWeights()), num(v.sceneSeconds(), 0)));

        noStimulus(md, v, goalFigure);
        byWeight(md, v, weightFigure);
        return md.toString();
    }

    private static void noStimulus(StringBuilder md, TopDownValidation v, String goalFigure) {
        md.append("**(a) No salient stimulus**\n\n");
        md.append("| run | cycles | winner at the goal | cycles before the winner reaches a new goal | winners recorded |"
                + " of them caused by the goal (ENDOGENOUS) |\n|---|---:|---:|---:|---:|---:|\n");
        for (TopDownValidation.GoalRun r : v.goalRuns()) {
            int n = r.cycles().size();
            md.append("| ").append(r.ior() ? "IOR on" : "IOR off (control)").append(" | ").append(n).append(" | ")
                    .append(r.atGoal()).append(" (").append(pct(r.atGoal(), n)).append(") | ").append(r.lagCycles())
                    .append(" | ").append(r.recorded()).append(" | ").append(r.endogenous()).append(" (")
                    .append(pct(r.endogenous(), r.recorded())).append(") |\n");
        }
        TopDownValidation.GoalRun off = v.goalRuns().get(1);
        TopDownValidation.GoalRun on = v.goalRuns().get(0);
        md.append(String.format(Locale.ROOT, "%nWithout IOR the winner is the goal in %s of the cycles; with IOR in %s:"
                + " the goal's winner runs SPEC §5's course, so %.0f s after it fired its inhibition lets another"
                + " direction win until M at the goal recovers ((1 + w)·M > 1), and the goal wins again. A winner at"
                + " the goal counts as ENDOGENOUS only when bottom-up alone would have chosen otherwise: on uniform"
                + " readings bottom-up ties and picks the lowest index, so the goal's winner at direction 0 is"
                + " EXOGENOUS. Recorded EXOGENOUS winners, IOR off: %s; IOR on: %s.%n%n",
                pct(off.atGoal(), off.cycles().size()), pct(on.atGoal(), on.cycles().size()),
                AttentionParameters.DEFAULTS.ior().courseMs() / 2000.0, exogenousAt(off), exogenousAt(on)));
        md.append(goalFigure);
    }

    private static void byWeight(StringBuilder md, TopDownValidation v, String weightFigure) {
        md.append("**(b) A salient stimulus, by the top-down weight**\n\n");
        md.append("| w | first winner, IOR off | goal / stimulus cycles, IOR off | first winner, IOR on |"
                + " ENDOGENOUS winners, IOR on | goal / stimulus cycles, IOR on |\n|---:|---|---:|---|---:|---:|\n");
        for (double w : TABLE_WEIGHTS) {
            TopDownValidation.Point a = at(v.fixedSweep(false), w);
            TopDownValidation.Point b = at(v.fixedSweep(true), w);
            md.append("| ").append(num(w, 1)).append(" | ").append(origin(a.first())).append(" | ")
                    .append(pct(a.atGoal(), a.cycles())).append(" / ").append(pct(a.atStimulus(), a.cycles()))
                    .append(" | ").append(origin(b.first())).append(" | ").append(b.endogenous()).append(" of ")
                    .append(b.recorded()).append(" | ").append(pct(b.atGoal(), b.cycles())).append(" / ")
                    .append(pct(b.atStimulus(), b.cycles())).append(" |\n");
        }
        double firstEndogenous = Double.NaN;
        for (TopDownValidation.Point p : v.fixedSweep(false)) {
            if (p.first() == Winner.Origin.ENDOGENOUS) {
                firstEndogenous = p.weight();
                break;
            }
        }
        md.append(String.format(Locale.ROOT, "%nOn the fixed readings the first winner is the stimulus (EXOGENOUS) up"
                + " to the margin and the goal (ENDOGENOUS) from w = %s on, the first weight of the sweep above %.3f;"
                + " without IOR that first winner keeps the focus for the whole run. With IOR the stimulus still wins"
                + " first below the margin, and the goal takes the focus while the stimulus is inhibited.%n%n",
                num(firstEndogenous, 1), TopDownValidation.MARGIN));
        md.append(String.format(Locale.ROOT, "In the %s scene (goal at direction %d):%n%n", v.sceneName(),
                TopDownValidation.SCENE_GOAL));
        md.append("| w | winners recorded | caused by the goal (ENDOGENOUS) | cycles with the winner at the goal |\n"
                + "|---:|---:|---:|---:|\n");
        for (TopDownValidation.Point p : v.sceneSweep()) {
            md.append("| ").append(num(p.weight(), 2)).append(" | ").append(p.recorded()).append(" | ")
                    .append(p.endogenous()).append(" (").append(pct(p.endogenous(), p.recorded())).append(") | ")
                    .append(p.atGoal()).append(" (").append(pct(p.atGoal(), p.cycles())).append(") |\n");
        }
        TopDownValidation.Point below = null;
        TopDownValidation.Point above = null;
        for (TopDownValidation.Point p : v.sceneSweep()) {
            if (p.atGoalShare() < 0.1) {
                below = p;
            } else if (above == null) {
                above = p;
            }
        }
        TopDownValidation.Point last = v.sceneSweep().get(v.sceneSweep().size() - 1);
        if (below != null && above != null) {
            md.append(String.format(Locale.ROOT, "%nIn the scene bottom-up keeps the winner off the goal up to w = %s"
                    + " (%s of the cycles at the goal; %s at w = 0); from w = %s on the goal holds the focus in %s of the"
                    + " cycles and more as w rises (%s at w = %s): the scene's bottom-up margin over the goal's direction"
                    + " is far smaller than the one salient ray's. With IOR a goal's winner is inhibited after its course"
                    + " and a bottom-up winner may take its place, so the share of ENDOGENOUS winners stays near half"
                    + " until even the inhibited goal ((1 + w)·M, M ≥ 0.3) outweighs the scene.%n%n",
                    num(below.weight(), 2), pct(below.atGoal(), below.cycles()),
                    pct(v.sceneSweep().get(0).atGoal(), v.sceneSweep().get(0).cycles()), num(above.weight(), 2),
                    pct(above.atGoal(), above.cycles()), pct(last.atGoal(), last.cycles()), num(last.weight(), 2)));
        } else {
            md.append('\n');
        }
        md.append(weightFigure);
    }

    /** How many recorded EXOGENOUS winners of a run were at the goal (and where) and away from it. */
    private static String exogenousAt(TopDownValidation.GoalRun r) {
        java.util.TreeSet<Integer> atGoal = new java.util.TreeSet<>();
        int goal = 0;
        int away = 0;
        for (TopDownValidation.Cycle c : r.cycles()) {
            if (c.recorded() == Winner.Origin.EXOGENOUS) {
                if (c.winner() == c.goal()) {
                    goal++;
                    atGoal.add(c.winner());
                } else {
                    away++;
                }
            }
        }
        return goal + " at the goal" + (atGoal.isEmpty() ? "" : " (direction " + joined(List.copyOf(atGoal)) + ")")
                + ", " + away + " away from it while it was inhibited";
    }

    private static String weights(double[] w) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < w.length; i++) {
            sb.append(i == 0 ? "" : ", ").append(new java.math.BigDecimal(Double.toString(w[i])).stripTrailingZeros()
                    .toPlainString());
        }
        return sb.toString();
    }

    private static TopDownValidation.Point at(List<TopDownValidation.Point> ps, double w) {
        for (TopDownValidation.Point p : ps) {
            if (Math.abs(p.weight() - w) < 1e-9) {
                return p;
            }
        }
        throw new IllegalArgumentException("no run at weight " + w);
    }

    private static String origin(Winner.Origin o) {
        return o == null ? "none" : o.name();
    }

    private static String joined(List<Integer> l) {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < l.size(); i++) {
            sb.append(i == 0 ? "" : i == l.size() - 1 ? " and " : ", ").append(l.get(i));
        }
        return sb.toString();
    }

    private static String num(double v, int decimals) {
        return Double.isNaN(v) ? "undefined" : String.format(Locale.ROOT, "%." + decimals + "f", v);
    }

    private static String pct(int count, int of) {
        return of == 0 ? "undefined" : num(100.0 * count / of, 1) + "%";
    }
}
