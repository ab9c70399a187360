package net.sf.jaer.chip;

import java.io.Serializable;
import net.sf.jaer.event.BasicEvent;

/**
 * Stand-in for jAER 3.3 {@code net.sf.jaer.chip.TypedEventExtractor} (abstract, but with no abstract methods:
 * {@code new TypedEventExtractor<PolarityEvent>(chip) {}} works with the stand-in and with real jAER). Shifts and
 * masks default to 0 and flips to false; the chip size used for flips is captured at construction.
 */
public abstract class TypedEventExtractor<T extends BasicEvent> implements EventExtractor2D<T>, Serializable {

    private static final long serialVersionUID = 1L;

    protected int xmask, ymask;
    protected byte xshift, yshift;
    protected int typemask;
    protected byte typeshift;
    protected boolean flipx, flipy, fliptype;
    private transient AEChip chip;
    private final int sizexm1, sizeym1, sizetypem1;

    public TypedEventExtractor(AEChip aechip) {
        chip = aechip;
        sizexm1 = chip.getSizeX() - 1;
        sizeym1 = chip.getSizeY() - 1;
        sizetypem1 = chip.getNumCellTypes() - 1;
    }

    @Override
    public short getXFromAddress(int addr) {
        int v = (addr & xmask) >>> xshift;
        return (short) (flipx ? sizexm1 - v : v);
    }

    @Override
    public short getYFromAddress(int addr) {
        int v = (addr & ymask) >>> yshift;
        return (short) (flipy ? sizeym1 - v : v);
    }

    @Override
    public byte getTypeFromAddress(int addr) {
        int v = (addr & typemask) >>> typeshift;
        return (byte) (fliptype ? sizetypem1 - v : v);
    }

    @Override
    public int getTypemask() {
        return typemask;
    }

    @Override
    public void setTypemask(int typemask) {
        this.typemask = typemask;
    }

    @Override
    public byte getTypeshift() {
        return typeshift;
    }

    @Override
    public void setTypeshift(byte typeshift) {
        this.typeshift = typeshift;
    }

    @Override
    public int getXmask() {
        return xmask;
    }

    @Override
    public void setXmask(int xmask) {
        this.xmask = xmask;
    }

    @Override
    public byte getXshift() {
        return xshift;
    }

    @Override
    public void setXshift(byte xshift) {
        this.xshift = xshift;
    }

    @Override
    public int getYmask() {
        return ymask;
    }

    @Override
    public void setYmask(int ymask) {
        this.ymask = ymask;
    }

    @Override
    public byte getYshift() {
        return yshift;
    }

    @Override
    public void setYshift(byte yshift) {
        this.yshift = yshift;
    }

    @Override
    public boolean isFlipx() {
        return flipx;
    }

    @Override
    public void setFlipx(boolean flipx) {
        this.flipx = flipx;
    }

    @Override
    public boolean isFlipy() {
        return flipy;
    }

    @Override
    public void setFlipy(boolean flipy) {
        this.flipy = flipy;
    }

    @Override
    public boolean isFliptype() {
        return fliptype;
    }

    @Override
    public void setFliptype(boolean fliptype) {
        this.fliptype = fliptype;
    }

    @Override
    public boolean matchesAddress(int addr1, int addr2) {
        return ((addr1 ^ addr2) & (xmask | ymask | typemask)) == 0;
    }

    @Override
    public int getAddressFromCell(int x, int y, int type) {
        if (flipx) {
            x = sizexm1 - x;
        }
        if (flipy) {
            y = sizeym1 - y;
        }
        if (fliptype) {
            type = sizetypem1 - type;
        }
        return (x << xshift) | (y << yshift) | (type << typeshift);
    }

    @Override
    public AEChip getChip() {
        return chip;
    }

    @Override
    public void setChip(AEChip chip) {
        this.chip = chip;
    }
}
