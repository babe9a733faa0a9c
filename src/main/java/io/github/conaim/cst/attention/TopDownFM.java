package io.github.conaim.cst.attention;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.Objects;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;

/**
 * CST 1.6's top-down feature map ({@code br.unicamp.cst.attention.TopDownFM}), with CST's
 * constructor and update rule: each region of the input image scores how close its mean colour
 * is to a goal.
 *
 * <p>The input (input number {@code get_sens}) holds an image of {@code resolution × resolution}
 * pixels, {@code qdn} values per pixel, row after row. The image is cut into
 * {@code convolution_ratio × convolution_ratio} square regions of side
 * {@code s = resolution / convolution_ratio}; for region {@code (n, m)}, element
 * {@code n · convolution_ratio + m} of the row, with {@code d_i = |mean_i − goal_i| / saturation}
 * for every channel {@code i}:
 * <pre>
 * 1 if every d_i &lt; 0.2, else 0.75 if every d_i &lt; 0.4, else 0.5 if every d_i &lt; 0.6,
 * else 0.25 if every d_i &lt; 0.8, else 0
 * </pre>
 * As CST: the last pixel of the input is never read (its scan stops one pixel short), and a
 * pixel the input does not reach keeps the value it had at the previous run (0 at first).
 *
 * <p>The memory named "WINNERS", when an input, is bound to {@link #winners}. An input holding
 * nothing (null or an empty list) publishes nothing and is not counted in {@link #steps}.
 */
public class TopDownFM extends FeatMapCodelet {

    private static final AtomicBoolean PACE_WARNED = new AtomicBoolean();
    private static final AtomicBoolean SHORT_WARNED = new AtomicBoolean();
    /** CST's pause at the start of a threaded run, ms. */
    static final long CST_SLEEP_MS = 300;

    private final float saturation;
    private final int old_resolution;
    private int time_graph;
    private final int convolution_ratio;
    private final String file = "tests/topDownFM.txt";
    private volatile CopyOnWriteArrayList<Float> goal;
    private final int qdn;
    private final int get_sens;
    private final boolean print_to_file;
    // the image, one array per channel, kept from run to run as CST keeps its own
    private float[][] channels;

    /**
     * @param get_sens          the index of the input memory in the input list
     * @param featmapname       the output memory's name
     * @param timeWin           the time window, the size of a buffer
     * @param mapDim            the dimension of the output row, at least {@code convolution_ratio²}
     * @param goal              the goal value of each channel, {@code qdn} values
     * @param saturation        the input's greatest value (255 for 8-bit images)
     * @param resolution        the side of the input image, in pixels
     * @param convolution_ratio the number of regions along each side
     * @param qdn               the number of values per pixel (channels)
     * @param print_to_file     CST's switch: append each row to {@code tests/topDownFM.txt}
     *                          under the working directory
     * @throws IllegalArgumentException for a size that is not positive, a goal of another
     *                                  length than {@code qdn}, a resolution smaller than the
     *                                  ratio or a row too short for the regions
     */
    public TopDownFM(int get_sens, String featmapname, int timeWin, int mapDim, CopyOnWriteArrayList<Float> goal,
            float saturation, int resolution, int convolution_ratio, int qdn, boolean print_to_file) {
        super(featmapname, timeWin, mapDim);
        String me = "TopDownFM '" + featmapname + "'";
        requirePositive("mapDim", mapDim, me);
        requirePositive("resolution", resolution, me);
        requirePositive("convolution_ratio", convolution_ratio, me);
        requirePositive("qdn", qdn, me);
        requireSaturation(saturation, me);
        requireImageSize(resolution, qdn, me);
        if (resolution < convolution_ratio) {
            throw new IllegalArgumentException(me + ": resolution " + resolution + " is smaller than convolution_ratio "
                    + convolution_ratio);
        }
        if (mapDim < convolution_ratio * convolution_ratio) {
            throw new IllegalArgumentException(me + ": mapDim " + mapDim + " cannot hold convolution_ratio² = "
                    + convolution_ratio * convolution_ratio + " regions");
        }
        if (get_sens < 0) {
            throw new IllegalArgumentException(me + ": get_sens must not be negative, got " + get_sens);
        }
        this.qdn = qdn;
        this.time_graph = 0;
        this.saturation = saturation;
        this.old_resolution = resolution;
        this.convolution_ratio = convolution_ratio;
        this.print_to_file = print_to_file;
        this.get_sens = get_sens;
        setName("TopDownFM[" + featmapname + "]");
        setGoal(goal);
    }

    /** Binds the output memory named {@code featmapname} and the input "WINNERS" (null if none). */
    @Override
    public void accessMemoryObjects() {
        featureMap = requireOutput(feat_map_name, MemoryObject.class);
        Memory w = getInput("WINNERS");
        winners = w instanceof MemoryObject ? (MemoryObject) w : null;
    }

    /**
     * @return the goal: the list itself, as CST (a change to it is checked when the map is next
     *         made); a copy when strict
     */
    public CopyOnWriteArrayList<Float> getGoal() {
        return isStrict() ? new CopyOnWriteArrayList<>(goal) : goal;
    }

    /**
     * @param new_goal the new goal, one value per channel; kept itself, not copied (as CST)
     * @throws IllegalArgumentException if it does not hold {@code qdn} values
     */
    public void setGoal(CopyOnWriteArrayList<Float> new_goal) {
        if (new_goal == null) {
            throw new IllegalArgumentException(getName() + ": the goal is null; give one value per channel (qdn = "
                    + qdn + ")");
        }
        checkGoal(new_goal);
        this.goal = new_goal;
    }

    private float[] checkGoal(CopyOnWriteArrayList<Float> g) {
        Object[] values = g.toArray();
        if (values.length != qdn) {
            throw new IllegalArgumentException(getName() + ": the goal has " + values.length + " values, one per channel "
                    + "is needed (qdn = " + qdn + ")");
        }
        float[] f = new float[qdn];
        for (int i = 0; i < qdn; i++) {
            if (!(values[i] instanceof Number)) {
                throw new IllegalArgumentException(getName() + ": goal value " + i + " is not a number: " + values[i]);
            }
            f[i] = ((Number) values[i]).floatValue();
            if (!Float.isFinite(f[i])) {
                throw new IllegalArgumentException(getName() + ": goal value " + i + " must be a finite pixel value, got "
                        + f[i]);
            }
        }
        return f;
    }

    @Override
    public void calculateActivation() {
        // CST does not use the activation here
    }

    private float[][] channels() {
        if (channels == null) {
            channels = new float[qdn][old_resolution * old_resolution];
        }
        return channels;
    }

    /**
     * The top-down map of the image last read (all regions 0-valued pixels before the first).
     *
     * @return {@code convolution_ratio²} values
     */
    public CopyOnWriteArrayList<Float> getFM() {
        return CstSupport.toList(regions(checkGoal(goal)));
    }

    private float[] regions(float[] g) {
        float[][] ch = channels();
        int side = old_resolution / convolution_ratio;
        float step = side;
        float area = side * side;
        float[] out = new float[convolution_ratio * convolution_ratio];
        float[] mean = new float[qdn];
        int k = 0;
        for (int n = 0; n < convolution_ratio; n++) {
            int y0 = (int) (n * step);
            int y1 = (int) (step + n * step);
            for (int m = 0; m < convolution_ratio; m++) {
                int x0 = (int) (m * step);
                int x1 = (int) (step + m * step);
                java.util.Arrays.fill(mean, 0f);
                for (int y = y0; y < y1; y++) {
                    for (int x = x0; x < x1; x++) {
                        for (int i = 0; i < qdn; i++) {
                            mean[i] = mean[i] + ch[i][y * old_resolution + x];
                        }
                    }
                }
                float worst = 0; // the greatest d_i decides the band
                boolean first = true;
                for (int i = 0; i < qdn; i++) {
                    float d = Math.abs(mean[i] / area - g[i]) / saturation;
                    if (first || d > worst || Float.isNaN(d)) {
                        worst = d;
                        first = false;
                    }
                }
                out[k++] = band(worst);
            }
        }
        return out;
    }

    private static float band(float worst) {
        if (worst < (float) 0.2) {
            return 1f;
        } else if (worst < (float) 0.4) {
            return 0.75f;
        } else if (worst < (float) 0.6) {
            return 0.5f;
        } else if (worst < (float) 0.8) {
            return 0.25f;
        }
        return 0f;
    }

    /** CST: the pixels, channel by channel, the last one excepted. */
    private void separate(float[] values, Memory input) {
        float[][] ch = channels();
        int capacity = old_resolution * old_resolution;
        int count = 0;
        for (int j = 0; j + qdn < values.length; j += qdn) {
            if (count >= capacity) {
                throw new IllegalStateException(getName() + ": input memory '" + input.getName() + "' holds "
                        + values.length + " values, more than resolution² × qdn = " + capacity * qdn);
            }
            for (int i = 0; i < qdn; i++) {
                ch[i][count] = values[j + i];
            }
            count++;
        }
        if (values.length < capacity * qdn) {
            shortImage(values.length, capacity * qdn, input, SHORT_WARNED);
        }
    }

    /** Reads the input image and publishes its top-down row. */
    @Override
    public void proc() {
        CstSupport.pace(this, CST_SLEEP_MS, PACE_WARNED);
        if (featureMap == null) {
            accessMemoryObjects();
        }
        Memory input = requireInputAt(get_sens);
        Object info = input.getI();
        CopyOnWriteArrayList<Float> row = startRow();
        float[] values = CstSupport.sensorValues(info, input, getName());
        if (values == null) {
            return;
        }
        float[] g = checkGoal(goal);
        separate(values, input);
        float[] map = regions(g);
        for (int j = 0; j < map.length; j++) {
            row.set(j, map[j]);
        }
        featureMap.setI(row);
        if (print_to_file) {
            CstSupport.printToFile(row, file, time_graph);
            time_graph++;
        }
        steps++;
    }
}
