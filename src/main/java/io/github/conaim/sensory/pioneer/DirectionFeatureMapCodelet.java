package io.github.conaim.sensory.pioneer;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.FeatureMapCodelet;
import io.github.conaim.sensory.SensorBuffer;
import io.github.conaim.sensory.Snapshot;
import java.util.List;

/**
 * The thesis's "Direction FM Generator" (§6.5, Fig. 6.7): F1 of eqs. 6.1–6.4 from the newest two
 * snapshots of the sonar buffer and of the laser buffer; see {@link PioneerFeatures} for the
 * equations and the normalisation. At the first cycle, with one snapshot in a buffer, that
 * sensor's part contributes nothing, so F1 is all zeros when neither has a previous reading.
 */
public class DirectionFeatureMapCodelet extends FeatureMapCodelet {

    private final Memory sonarBuffer;
    private final Memory laserBuffer;
    private final PioneerFeatures features;

    /**
     * @param sonarBuffer the memory holding the sonar's {@link SensorBuffer} of {@code double[]}
     * @param laserBuffer the memory holding the laser's {@link SensorBuffer} of {@code double[]}
     * @param featureMap  the memory that receives F1
     * @param parameters  the feature parameters
     */
    public DirectionFeatureMapCodelet(Memory sonarBuffer, Memory laserBuffer, MemoryObject featureMap,
            PioneerFeatureParameters parameters) {
        super(List.of(sonarBuffer, laserBuffer), featureMap, parameters.sonarCount());
        this.sonarBuffer = sonarBuffer;
        this.laserBuffer = laserBuffer;
        this.features = new PioneerFeatures(parameters);
        setName("DirectionFeatureMap");
    }

    @Override
    protected boolean computeFeatures(double[] out) {
        SensorBuffer<?> sonar = buffer(sonarBuffer);
        SensorBuffer<?> laser = buffer(laserBuffer);
        double[] sonarNow;
        double[] sonarPrev;
        double[] laserNow;
        double[] laserPrev;
        synchronized (sonar) {
            if (sonar.size() == 0) {
                return false;
            }
            sonarNow = values(sonar.get(0), sonarBuffer);
            sonarPrev = sonar.size() > 1 ? values(sonar.get(1), sonarBuffer) : null;
        }
        synchronized (laser) {
            if (laser.size() == 0) {
                return false;
            }
            laserNow = values(laser.get(0), laserBuffer);
            laserPrev = laser.size() > 1 ? values(laser.get(1), laserBuffer) : null;
        }
        features.direction(sonarPrev, sonarNow, laserPrev, laserNow, out);
        return true;
    }

    static SensorBuffer<?> buffer(Memory m) {
        Object info = m.getI();
        if (!(info instanceof SensorBuffer)) {
            throw new IllegalStateException("memory '" + m.getName() + "' holds "
                    + (info == null ? "nothing" : "a " + info.getClass().getTypeName()) + ", expected a SensorBuffer");
        }
        return (SensorBuffer<?>) info;
    }

    static double[] values(Snapshot<?> s, Memory m) {
        if (!(s.value() instanceof double[])) {
            throw new IllegalStateException("buffer '" + m.getName() + "' holds " + s.value().getClass().getTypeName()
                    + " readings, expected double[]");
        }
        return (double[]) s.value();
    }
}
