package io.github.conaim.sim.scene;

/**
 * An axis-aligned rectangle where random start positions are drawn (uniformly, by area).
 *
 * @param minX lower x, m
 * @param minY lower y, m
 * @param maxX upper x, m
 * @param maxY upper y, m
 */
public record StartRegion(double minX, double minY, double maxX, double maxY) {

    /** @return the region's area, m² */
    public double area() {
        return (maxX - minX) * (maxY - minY);
    }
}
