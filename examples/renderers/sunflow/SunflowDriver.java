// Renders one Sunflow 0.07 scene file (.sc) into a linear float EXR, for the Sunflow adapter
// (examples/renderers/sunflow/sunflow-adapter.py; docs/testing-your-renderer.md).
//
//   java -XX:-UsePerfData -cp /usr/share/java/sunflow.jar:sunflow-driver.jar SunflowDriver SCENE.sc OUT.exr
//
// Debian's sunflow package does not register the .sc parser with its plugin registry, so its own
// command line reads no scene; this calls the parser (org.sunflow.core.parser.SCParser) directly
// and renders through SunflowAPI.render with a Display that keeps each pixel's float RGB as
// Sunflow's bucket renderer hands it over (BucketRenderer.renderBucket: the filtered samples, no
// clamping, no gamma). Those values are written with Sunflow's own EXR writer
// (org.sunflow.image.writers.EXRBitmapWriter), configured for float32 channels: its default, as
// its file display uses it, is half floats, and its other formats are 8-bit. The same values as a
// float PFM converted by OpenImageIO's oiiotool, bit for bit (`crosscheck compare --fail 0`),
// without oiiotool's 0.3 CPU s start a render.
//
// Any warning or error Sunflow prints (an unknown token, a shader it cannot make) fails the run
// with status 1: Sunflow goes on after them, and the image would not be the scene written.
import java.io.IOException;
import org.sunflow.SunflowAPI;
import org.sunflow.core.Display;
import org.sunflow.core.parser.SCParser;
import org.sunflow.image.Color;
import org.sunflow.image.writers.EXRBitmapWriter;
import org.sunflow.system.UI;
import org.sunflow.system.UserInterface;

public final class SunflowDriver implements Display, UserInterface {
    private int width;
    private int height;
    private float[] rgb;
    private int problems;

    // Display: Sunflow calls these from its render threads, one bucket at a time; (x, y) is the
    // bucket's top-left pixel, y counted from the top row (BucketRenderer: cy = H - (y0 + 0.5)).
    @Override
    public void imageBegin(int w, int h, int bucketSize) {
        width = w;
        height = h;
        rgb = new float[3 * w * h];
    }

    @Override
    public void imagePrepare(int x, int y, int w, int h, int id) {}

    @Override
    public synchronized void imageUpdate(int x, int y, int w, int h, Color[] data, float[] alpha) {
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++)
                put(x + i, y + j, data[j * w + i]);
    }

    @Override
    public synchronized void imageFill(int x, int y, int w, int h, Color c, float alpha) {
        for (int j = 0; j < h; j++)
            for (int i = 0; i < w; i++)
                put(x + i, y + j, c);
    }

    @Override
    public void imageEnd() {}

    private void put(int x, int y, Color c) {
        float[] v = c.getRGB();
        int o = 3 * (y * width + x);
        rgb[o] = v[0];
        rgb[o + 1] = v[1];
        rgb[o + 2] = v[2];
    }

    // UserInterface: information is dropped, warnings and errors go to stderr and fail the run.
    @Override
    public synchronized void print(UI.Module m, UI.PrintLevel level, String s) {
        if (level == UI.PrintLevel.WARN || level == UI.PrintLevel.ERROR) {
            problems++;
            System.err.println("sunflow: " + UI.formatOutput(m, level, s));
        }
    }

    @Override
    public void taskStart(String s, int min, int max) {}

    @Override
    public void taskUpdate(int current) {}

    @Override
    public void taskStop() {}

    // A tiled EXR of float32 R, G, B and A (1 everywhere), zip-compressed, in tiles of 32 pixels,
    // rows from the top.
    private void writeExr(String path) throws IOException {
        final int tile = 32;
        EXRBitmapWriter out = new EXRBitmapWriter();
        out.configure("compression", "zip");
        out.configure("channeltype", "float");
        out.openFile(path);
        out.writeHeader(width, height, tile);
        for (int y0 = 0; y0 < height; y0 += tile)
            for (int x0 = 0; x0 < width; x0 += tile) {
                int w = Math.min(tile, width - x0), h = Math.min(tile, height - y0);
                Color[] c = new Color[w * h];
                float[] alpha = new float[w * h];
                for (int j = 0; j < h; j++)
                    for (int i = 0; i < w; i++) {
                        int o = 3 * ((y0 + j) * width + x0 + i);
                        c[j * w + i] = new Color(rgb[o], rgb[o + 1], rgb[o + 2]);
                        alpha[j * w + i] = 1;
                    }
                out.writeTile(x0, y0, w, h, c, alpha);
            }
        out.closeFile();
    }

    public static void main(String[] args) throws IOException {
        if (args.length != 2) {
            System.err.println("usage: SunflowDriver SCENE.sc OUT.exr");
            System.exit(2);
        }
        SunflowDriver driver = new SunflowDriver();
        UI.set(driver);
        SunflowAPI api = new SunflowAPI();
        if (!new SCParser().parse(args[0], api) || driver.problems > 0) {
            System.err.println("sunflow: cannot read " + args[0]);
            System.exit(1);
        }
        // One render thread: the image does not depend on it (no sampling is random), and the
        // conformance run shares its cores with the rest of the tests.
        api.parameter("threads", 1);
        api.options(SunflowAPI.DEFAULT_OPTIONS);
        api.render(SunflowAPI.DEFAULT_OPTIONS, driver);
        if (driver.problems > 0 || driver.rgb == null) {
            System.err.println("sunflow: the render failed");
            System.exit(1);
        }
        driver.writeExr(args[1]);
    }
}
