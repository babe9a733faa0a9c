package io.github.conaim.sensory.pioneer;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import io.github.conaim.sensory.FeatureMapCodelet;
import io.github.conaim.sensory.SensorBuffer;
import java.util.List;

/**
 * The thesis's "Distance FM Generator" (§6.5, Fig. 6.7): F2 of eq. 6.5, reduced to one value per
 * sonar by the max over each laser slice, from the newest snapshot of the laser buffer; see
 * {@link PioneerFeatures} for the equation and why the normalisation by mr is applied once.
 */
public class DistanceFeatureMapCodelet extends FeatureMapCodelet {

    private final Memory laserBuffer;
    private final PioneerFeatures features;

    /**
     * @param laserBuffer the memory holding the laser's {@link SensorBuffer} of {@code double[]}
     * @param featureMap  the memory that receives F2
     * @param parameters  the feature parameters
     */
    public DistanceFeatureMapCodelet(Memory laserBuffer, MemoryObject featureMap, PioneerFeatureParameters parameters) {
        super(List.of(laserBuffer), featureMap, parameters.sonarCount());
        this.laserBuffer = laserBuffer;
        this.features = new PioneerFeatures(parameters);
        setName("DistanceFeatureMap");
    }

    @Override
    protected boolean computeFeatures(double[] out) {
        SensorBuffer<?> laser = DirectionFeatureMapCodelet.buffer(laserBuffer);
        double[] now;
        synchronized (laser) {
            if (laser.size() == 0) {
                return false;
            }
            now = DirectionFeatureMapCodelet.values(laser.get(0), laserBuffer);
        }
        features.distance(now, out);
        return true;
    }
}
