package io.github.conaim.cst.attention;

import io.github.conaim.core.Memory;
import io.github.conaim.core.MemoryObject;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * CST 1.6's bottom-up feature map ({@code br.unicamp.cst.attention.BottomUpFM}), with CST's
 * constructor and update rule.
 *
 * <p>The input (input number {@code get_sens}) holds an image of {@code resolution × resolution}
 * pixels, {@code qdn} values per pixel, row after row; channel {@code qd} of each pixel is read.
 * The image is cut into {@code convolution_ratio × convolution_ratio} square regions of side
 * {@code s = resolution / convolution_ratio} (integer division). Region {@code (n, m)}, row
 * {@code n}, column {@code m}, becomes element {@code n · convolution_ratio + m} of the row:
 * <pre>
 * d = (mean of the region's pixels) − (mean of all resolution² pixels)
 * v = d / saturation;   element = 1 if v &gt; 1, 0 if v &lt; 0.001, else v
 * </pre>
 * in float arithmetic, as CST. The rest of the row, up to {@code mapDim}, stays 0.
 *
 * <p>Besides CST's list of floats, the input may hold a {@code float[]} or {@code double[]}, or
 * a sensor buffer of {@code io.github.conaim.cst.sensory.SensorBufferCodelet} (a list of memory
 * objects, whose newest one is read); CST would throw on these. An input holding nothing
 * (null or an empty list) publishes nothing and is not counted in {@link #steps}.
 */
public class BottomUpFM extends FeatMapCodelet {

    private static final Logger LOG = LoggerFactory.getLogger(BottomUpFM.class);
    private static final AtomicBoolean PACE_WARNED = new AtomicBoolean();
    private static final AtomicBoolean SHORT_WARNED = new AtomicBoolean();
    /** CST's pause at the start of a threaded run, ms. */
    static final long CST_SLEEP_MS = 50;

    private final float saturation;
    private final int original_resolution;
    private int time_graph;
    private final int convolution_ratio;
    private final int qdn;
    private final int get_sens;
    private final int qd;
    private final boolean print_to_file;
    private final boolean debug;
    private final String file = "tests/bottomUpFM.txt";

    /**
     * @param get_sens          the index of the input memory in the input list
     * @param featmapname       the output memory's name
     * @param timeWin           the time window, the size of a buffer
     * @param mapDim            the dimension of the output row, at least {@code convolution_ratio²}
     * @param saturation        the input's greatest value (255 for 8-bit images)
     * @param resolution        the side of the input image, in pixels
     * @param convolution_ratio the number of regions along each side
     * @param qdn               the number of values per pixel (channels)
     * @param qd                the channel read, in [0, qdn)
     * @param print_to_file     CST's switch: append each row to {@code tests/bottomUpFM.txt}
     *                          under the working directory
     * @param debug             CST's switch: log the inputs and rows at INFO
     * @throws IllegalArgumentException for a size that is not positive, a channel outside
     *                                  [0, qdn), a resolution smaller than the ratio or a row
     *                                  too short for the regions
     */
    public BottomUpFM(int get_sens, String featmapname, int timeWin, int mapDim, float saturation, int resolution,
            int convolution_ratio, int qdn, int qd, boolean print_to_file, boolean debug) {
        super(featmapname, timeWin, mapDim);
        String me = "BottomUpFM '" + featmapname + "'";
        requirePositive("mapDim", mapDim, me);
        requirePositive("resolution", resolution, me);
        requirePositive("convolution_ratio", convolution_ratio, me);
        requirePositive("qdn", qdn, me);
        requireSaturation(saturation, me);
        requireImageSize(resolution, qdn, me);
        if (qd < 0 || qd >= qdn) {
            throw new IllegalArgumentException(me + ": channel qd = " + qd + " outside [0, qdn = " + qdn + ")");
        }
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
        this.time_graph = 0;
        this.saturation = saturation;
        this.original_resolution = resolution;
        this.convolution_ratio = convolution_ratio;
        this.qdn = qdn;
        this.qd = qd;
        this.print_to_file = print_to_file;
        this.get_sens = get_sens;
        this.debug = debug;
        setName("BottomUpFM[" + featmapname + "]");
    }

    /** Binds the output memory named {@code featmapname}. */
    @Override
    public void accessMemoryObjects() {
        featureMap = requireOutput(feat_map_name, MemoryObject.class);
    }

    @Override
    public void calculateActivation() {
        // CST does not use the activation here
    }

    /**
     * The bottom-up map of one channel of an image (the regions' rule in the class comment).
     *
     * @param data_Array the channel's {@code resolution²} values, row after row
     * @return {@code convolution_ratio²} values
     * @throws IllegalArgumentException if {@code data_Array} does not hold {@code resolution²} values
     */
    public CopyOnWriteArrayList<Float> getFM(CopyOnWriteArrayList<Float> data_Array) {
        if (data_Array == null) {
            throw new IllegalArgumentException(getName() + ": getFM needs an image (data_Array), got null");
        }
        int n = original_resolution * original_resolution;
        if (data_Array.size() != n) {
            throw new IllegalArgumentException(getName() + ": getFM needs resolution² = " + n + " values, got "
                    + data_Array.size());
        }
        float[] data = new float[n];
        for (int i = 0; i < n; i++) {
            data[i] = data_Array.get(i);
        }
        return CstSupport.toList(regions(data));
    }

    private float[] regions(float[] data) {
        float sum = 0;
        for (float value : data) {
            sum += value;
        }
        float meanAll = sum / data.length;
        int side = original_resolution / convolution_ratio;
        float area = side * side;
        float step = side;
        float[] out = new float[convolution_ratio * convolution_ratio];
        int k = 0;
        for (int n = 0; n < convolution_ratio; n++) {
            int y0 = (int) (n * step);
            int y1 = (int) (step + n * step);
            for (int m = 0; m < convolution_ratio; m++) {
                int x0 = (int) (m * step);
                int x1 = (int) (step + m * step);
                float regionSum = 0;
                for (int y = y0; y < y1; y++) {
                    for (int x = x0; x < x1; x++) {
                        regionSum += data[y * original_resolution + x];
                    }
                }
                float v = (regionSum / area - meanAll) / saturation;
                out[k++] = v > 1 ? 1f : (v < 0.001 ? 0f : v);
            }
        }
        return out;
    }

    /** CST: channel {@code qd} of each pixel, into an image of {@code resolution²} values (zeros after the input's end). */
    private float[] channel(float[] values, Memory input) {
        int n = original_resolution * original_resolution;
        int pixels = values.length < qdn ? 0 : (values.length - qdn) / qdn + 1;
        if (pixels > n) {
            throw new IllegalStateException(getName() + ": input memory '" + input.getName() + "' holds "
                    + values.length + " values, more than resolution² × qdn = " + n * qdn);
        }
        if (pixels < n) {
            shortImage(values.length, n * qdn, input, SHORT_WARNED);
        }
        float[] data = new float[n];
        for (int p = 0; p < pixels; p++) {
            data[p] = values[p * qdn + qd];
        }
        return data;
    }

    /** Reads the input image and publishes its bottom-up row. */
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
        float[] data = channel(values, input);
        float[] mean = regions(data);
        for (int j = 0; j < mean.length; j++) {
            row.set(j, mean[j]);
        }
        if (debug) {
            LOG.info("{}: input of {} values, row {}", getName(), values.length, row);
        }
        featureMap.setI(row);
        if (print_to_file) {
            CstSupport.printToFile(row, file, time_graph);
            time_graph++;
        }
        steps++;
    }
}
