package org.collisionsim.mavlink;

import io.dronefleet.mavlink.MavlinkConnection;
import io.dronefleet.mavlink.annotations.MavlinkFieldInfo;
import io.dronefleet.mavlink.annotations.MavlinkMessageBuilder;
import io.dronefleet.mavlink.serialization.payload.MavlinkPayloadDeserializer;
import io.dronefleet.mavlink.serialization.payload.MavlinkPayloadSerializer;
import io.dronefleet.mavlink.util.EnumValue;
import io.dronefleet.mavlink.util.WireFieldInfoComparator;
import io.dronefleet.mavlink.util.reflection.MavlinkReflection;
import java.lang.reflect.Field;
import java.lang.reflect.InvocationTargetException;
import java.lang.reflect.Method;
import java.lang.reflect.ParameterizedType;
import java.lang.reflect.Type;
import java.math.BigInteger;
import java.nio.ByteBuffer;
import java.nio.ByteOrder;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;

/**
 * dronefleet's reflection payload (de)serializer, byte for byte, with the reflection done once per message class:
 * dronefleet lists, filters and sorts every method of the class and reads their annotations for every message,
 * which was most of the CPU of a few hundred emulated drones. {@link #install} puts it into a connection;
 * CachedPayloadCodecTest checks it against dronefleet's own on every message type of the dialects.
 */
public final class CachedPayloadCodec implements MavlinkPayloadSerializer, MavlinkPayloadDeserializer {

    /** One codec serves every connection: it holds only layouts derived from the message classes. */
    private static final CachedPayloadCodec INSTANCE = new CachedPayloadCodec();

    private static final Comparator<MavlinkFieldInfo> WIRE_ORDER = new WireFieldInfoComparator();

    /** The wire layout of one message class, read once: a pure function of the class, not state. */
    private static final ClassValue<Layout> LAYOUTS = new ClassValue<>() {
        @Override
        protected Layout computeValue(Class<?> type) {
            return Layout.of(type);
        }
    };

    private static final int MAX_ENUM_VALUES_KEPT = 1024;

    /** Decoded enum values (immutable) by enum class and number: a cache of derived data, bounded per class. */
    private static final ClassValue<Map<Integer, EnumValue<?>>> ENUM_VALUES = new ClassValue<>() {
        @Override
        protected Map<Integer, EnumValue<?>> computeValue(Class<?> type) {
            return new ConcurrentHashMap<>();
        }
    };

    private CachedPayloadCodec() {
    }

    static CachedPayloadCodec instance() {
        return INSTANCE;
    }

    /**
     * Makes a dronefleet connection use this codec. Its builder offers no way to choose one, so the two fields are
     * set by reflection (dronefleet is on the class path, its classes open to us).
     */
    public static MavlinkConnection install(MavlinkConnection connection) {
        try {
            set(connection, "serializer", INSTANCE);
            set(connection, "deserializer", INSTANCE);
        } catch (ReflectiveOperationException | RuntimeException e) {
            // an incompatible dronefleet: its own codec still works, only slower
            System.err.println("warning: MAVLink codec left uncached: " + e);
        }
        return connection;
    }

    private static void set(MavlinkConnection c, String name, Object value) throws ReflectiveOperationException {
        Field f = MavlinkConnection.class.getDeclaredField(name);
        f.setAccessible(true);
        f.set(c, value);
    }

    /**
     * One field: the getter of the message, the setter of its builder, its place on the wire, and the annotation's
     * values (calls on an annotation go through a proxy and a map lookup).
     */
    private record Slot(Method getter, Method setter, Type setterType, int offset, int length, int unitSize,
                        boolean signed, Class<?> enumType) {
    }

    private record Layout(int length, Method builderFactory, Method build, Slot[] getters, Slot[] setters) {

        static Layout of(Class<?> type) {
            try {
                Method factory = Arrays.stream(type.getMethods())
                        .filter(m -> m.isAnnotationPresent(MavlinkMessageBuilder.class)).findFirst().orElse(null);
                Slot[] getters = slots(type.getMethods(), false);
                int length = getters.length == 0 ? 0
                        : getters[getters.length - 1].offset + getters[getters.length - 1].length;
                if (factory == null) {
                    return new Layout(length, null, null, getters, new Slot[0]);
                }
                Class<?> builder = factory.getReturnType();
                return new Layout(length, factory, builder.getMethod("build"), getters,
                        slots(builder.getMethods(), true));
            } catch (NoSuchMethodException e) {
                throw new IllegalArgumentException("not a MAVLink message: " + type.getName(), e);
            }
        }

        private static Slot[] slots(Method[] methods, boolean setters) {
            List<Method> annotated = Arrays.stream(methods)
                    .filter(m -> m.isAnnotationPresent(MavlinkFieldInfo.class))
                    .sorted((a, b) -> WIRE_ORDER.compare(a.getAnnotation(MavlinkFieldInfo.class),
                            b.getAnnotation(MavlinkFieldInfo.class)))
                    .toList();
            Slot[] slots = new Slot[annotated.size()];
            int offset = 0;
            for (int i = 0; i < slots.length; i++) {
                Method m = annotated.get(i);
                MavlinkFieldInfo info = m.getAnnotation(MavlinkFieldInfo.class);
                int length = info.unitSize() * Math.max(info.arraySize(), 1);
                Type[] params = m.getGenericParameterTypes();
                Type setterType = setters && params.length == 1 ? params[0] : null;
                slots[i] = new Slot(setters ? null : m, setters ? m : null, setterType, offset, length,
                        info.unitSize(), info.signed(), info.enumType());
                offset += length;
            }
            return slots;
        }
    }

    // ---------------------------------------------------------------- serializing

    @Override
    public byte[] serialize(Object message) {
        Layout layout = LAYOUTS.get(message.getClass());
        if (layout.length > 255) {
            throw new IllegalStateException("payload length > 255 for message " + message.getClass().getName());
        }
        byte[] payload = new byte[layout.length];
        for (Slot s : layout.getters) {
            Object value;
            try {
                value = s.getter.invoke(message);
            } catch (IllegalAccessException | InvocationTargetException e) {
                throw new IllegalStateException(e);
            }
            if (value != null) {
                write(value, payload, s.offset, s.offset + s.length, s.unitSize);
            }
        }
        return payload;
    }

    private static void write(Object value, byte[] p, int from, int to, int unitSize) {
        if (value instanceof Integer i) {
            writeLong(i, p, from, to);
        } else if (value instanceof Long l) {
            writeLong(l, p, from, to);
        } else if (value instanceof BigInteger b) {
            writeLong(b.longValue(), p, from, to);
        } else if (value instanceof Float f) {
            if (to - from != 4) {
                throw new IllegalArgumentException("length != 4");
            }
            ByteBuffer.wrap(p).order(ByteOrder.LITTLE_ENDIAN).putFloat(from, f);
        } else if (value instanceof Double d) {
            if (to - from != 8) {
                throw new IllegalArgumentException("length != 8");
            }
            ByteBuffer.wrap(p).order(ByteOrder.LITTLE_ENDIAN).putDouble(from, d);
        } else if (value instanceof Enum<?> e) {
            MavlinkReflection.getEnumEntry(e).ifPresent(entry -> writeLong(entry.value(), p, from, to));
        } else if (value instanceof EnumValue<?> e) {
            writeLong(e.value(), p, from, to);
        } else if (value instanceof String s) {
            writeBytes(s.getBytes(StandardCharsets.UTF_8), p, from, to);
        } else if (value instanceof byte[] b) {
            writeBytes(b, p, from, to);
        } else if (value instanceof List<?> list) {
            if (list.size() > (to - from) / unitSize) {
                throw new IllegalStateException("too many items in list");
            }
            int pos = from;
            for (Object item : list) {
                write(item, p, pos, pos + unitSize, 1);
                pos += unitSize;
            }
        } else {
            throw new IllegalStateException("unrecognized field type " + value.getClass().getName());
        }
    }

    private static void writeLong(long v, byte[] p, int from, int to) {
        for (int i = from, shift = 0; i < to; i++, shift++) {
            p[i] = (byte) ((v >> (shift * 8)) & 0xFF);
        }
    }

    private static void writeBytes(byte[] src, byte[] p, int from, int to) {
        System.arraycopy(src, 0, p, from, Math.min(to - from, src.length));
    }

    // ---------------------------------------------------------------- deserializing

    @Override
    @SuppressWarnings("unchecked")
    public <T> T deserialize(byte[] payload, Class<T> type) {
        Layout layout = LAYOUTS.get(type);
        if (layout.builderFactory == null) {
            throw new IllegalArgumentException("no builder for " + type.getName());
        }
        try {
            Object builder = layout.builderFactory.invoke(null);
            for (Slot s : layout.setters) {
                // a MAVLink 2 payload lacks its trailing zeros: the field reads as zero-padded
                byte[] field = new byte[s.length];
                if (s.offset < payload.length) {
                    System.arraycopy(payload, s.offset, field, 0, Math.max(0, Math.min(s.length,
                            payload.length - s.offset)));
                }
                if (s.setterType == null) {
                    throw new IllegalStateException("builder method " + s.setter + " takes no single value");
                }
                s.setter.invoke(builder, value(s.setterType, field, 0, field.length, s));
            }
            return (T) layout.build.invoke(builder);
        } catch (IllegalAccessException | InvocationTargetException e) {
            throw new IllegalStateException("cannot build " + type.getName(), e);
        }
    }

    private static Object value(Type type, byte[] d, int from, int to, Slot info) {
        if (type instanceof Class<?> c) {
            if (c == int.class || c == Integer.class) {
                return (int) integer(d, from, to, info.signed);
            }
            if (c == long.class || c == Long.class) {
                return integer(d, from, to, info.signed);
            }
            if (c == float.class || c == Float.class) {
                return ByteBuffer.wrap(d).order(ByteOrder.LITTLE_ENDIAN).getFloat(from);
            }
            if (c == double.class || c == Double.class) {
                return ByteBuffer.wrap(d).order(ByteOrder.LITTLE_ENDIAN).getDouble(from);
            }
            if (c == String.class) {
                int end = 0;
                while (end < d.length && d[end] != 0) {
                    end++;
                }
                return new String(d, 0, end, StandardCharsets.UTF_8);
            }
            if (c == byte[].class) {
                return d;
            }
            if (c == BigInteger.class) {
                byte[] bigEndian = new byte[d.length];
                for (int i = 0; i < d.length; i++) {
                    bigEndian[i] = d[d.length - 1 - i];
                }
                return new BigInteger(bigEndian);
            }
            return null;
        }
        if (type instanceof ParameterizedType p && p.getRawType() instanceof Class<?> raw) {
            if (raw == EnumValue.class) {
                return enumValue(info.enumType, (int) integer(d, from, to, info.signed));
            }
            if (raw == List.class && p.getActualTypeArguments()[0] instanceof Class<?> item) {
                int unit = info.unitSize;
                List<Object> list = new ArrayList<>(d.length / unit);
                for (int i = 0; i < d.length; i += unit) {
                    list.add(value(item, d, i, i + unit, info));
                }
                return Collections.unmodifiableList(list);
            }
        }
        return null;
    }

    /**
     * dronefleet looks the entry up among the enum's fields on every call; values are few (modes, states, flags
     * combinations), so they are kept, up to a bound against a peer sending arbitrary numbers.
     */
    @SuppressWarnings({"unchecked", "rawtypes"})
    private static EnumValue<?> enumValue(Class<?> type, int value) {
        Map<Integer, EnumValue<?>> known = ENUM_VALUES.get(type);
        EnumValue<?> e = known.get(value);
        if (e == null) {
            e = EnumValue.create((Class<Enum>) type, value);
            if (known.size() < MAX_ENUM_VALUES_KEPT) {
                known.put(value, e);
            }
        }
        return e;
    }

    private static long integer(byte[] d, int from, int to, boolean signed) {
        long v = 0;
        for (int i = from; i < Math.min(d.length, to); i++) {
            v |= (long) (d[i] & 0xFF) << ((i - from) * 8);
        }
        if (signed) {
            int signBit = (to - from) * 8 - 1;
            if ((v >> signBit) == 1) {
                v |= -1L << signBit;
            }
        }
        return v;
    }
}
