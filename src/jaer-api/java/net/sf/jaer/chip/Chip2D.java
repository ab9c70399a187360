package net.sf.jaer.chip;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.chip.Chip2D}: pixel array size and pixel pitch. The pitch defaults
 * to 10 um (jAER's default); DAVIS cameras set 18.5 um.
 */
public class Chip2D extends Chip {

    public static final String EVENT_SIZEX = "sizeX", EVENT_SIZEY = "sizeY", EVENT_NUM_CELL_TYPES = "numCellTypes",
            EVENT_SIZE_SET = "EVENT_SIZE_SET";

    protected int sizeX;
    protected int sizeY;
    protected int numCellTypes;
    private float pixelWidthUm = 10;
    private float pixelHeightUm = 10;

    public Chip2D() {
        super();
    }

    public int getSizeX() {
        return sizeX;
    }

    /** Fires EVENT_SIZE_SET on {@link #getSupport()} once sizeX*sizeY*numCellTypes is non-zero. */
    public void setSizeX(int sizeX) {
        int old = numCells();
        this.sizeX = sizeX;
        fireSizeSet(old);
    }

    public int getSizeY() {
        return sizeY;
    }

    public void setSizeY(int sizeY) {
        int old = numCells();
        this.sizeY = sizeY;
        fireSizeSet(old);
    }

    void fireSizeSet(int oldCells) {
        int now = numCells();
        if (now > 0) {
            getSupport().firePropertyChange(EVENT_SIZE_SET, oldCells, now);
        }
    }

    private int numCells() {
        return sizeX * sizeY * numCellTypes;
    }

    public java.awt.Point getCenterPixel() {
        return new java.awt.Point(getSizeX() / 2, getSizeY() / 2);
    }

    public int getMaxSize() {
        return Math.max(sizeX, sizeY);
    }

    public int getMinSize() {
        return Math.min(sizeX, sizeY);
    }

    public int getNumCells() {
        return numCells();
    }

    public int getNumPixels() {
        return sizeX * sizeY;
    }

    public float getPixelWidthUm() {
        return pixelWidthUm;
    }

    public void setPixelWidthUm(float pixelWidthUm) {
        this.pixelWidthUm = pixelWidthUm;
    }

    public float getPixelHeightUm() {
        return pixelHeightUm;
    }

    public void setPixelHeightUm(float pixelHeightUm) {
        this.pixelHeightUm = pixelHeightUm;
    }
}
