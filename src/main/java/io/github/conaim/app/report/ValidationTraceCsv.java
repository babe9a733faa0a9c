package io.github.conaim.app.report;

import io.github.conaim.experiment.validation.ValidationExperiment.Result;
import io.github.conaim.experiment.validation.ValidationSample;
import io.github.conaim.experiment.validation.ValidationSample.MapKind;

/** A validation run's trace as CSV ({@code trace-<run>.csv}): one row per cycle, the robot, then the five maps. */
final class ValidationTraceCsv {

    private ValidationTraceCsv() {
    }

    /** @see ValidationReport#csv */
    static String format(Result r) {
        StringBuilder sb = new StringBuilder("t_ms,winner,recorded,robot_x,robot_y,robot_yaw,robot_bearing_rad,"
                + "robot_distance_m,robot_index");
        for (MapKind k : MapKind.values()) {
            for (int i = 0; i < r.initialM().length; i++) {
                sb.append(',').append(k.label()).append(i);
            }
        }
        sb.append('\n');
        for (ValidationSample s : r.trace()) {
            sb.append(s.tMs()).append(',').append(s.winner()).append(',').append(s.recorded() ? 1 : 0);
            if (s.robot() == null) {
                sb.append(",,,,,"); // five empty robot fields
            } else {
                sb.append(',').append(s.robot().x()).append(',').append(s.robot().y()).append(',')
                        .append(s.robot().yaw()).append(',').append(s.robotBearing()).append(',')
                        .append(s.robotDistance());
            }
            sb.append(',').append(s.robotIndex());
            for (MapKind k : MapKind.values()) {
                double[] m = s.map(k);
                for (int i = 0; i < r.initialM().length; i++) {
                    sb.append(',');
                    if (m != null) {
                        sb.append(m[i]);
                    }
                }
            }
            sb.append('\n');
        }
        return sb.toString();
    }
}
