//! Reading accessors from loaded buffers with every range checked first: a view inside its buffer, every element
//! inside its view, sparse indices inside the accessor — all with overflow-checked arithmetic, and the output
//! charged to the file's memory budget before it is allocated.

use gltf::json::accessor::{ComponentType, Type};
use gltf::json::validation::Checked;
use gltf::json::{Accessor, Root};

use crate::budget::MemoryBudget;
use crate::error::Problem;

/// An accessor's elements, every component converted to f64 (exact for all glTF component types), normalised
/// integers mapped to [0, 1] or [−1, 1] as glTF 2.0 §3.11 specifies.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Values {
    /// Components per element (1 for SCALAR … 16 for MAT4).
    pub components: usize,
    /// `count · components` values, element after element.
    pub data: Vec<f64>,
    /// The component type as stored.
    pub component_type: ComponentType,
    /// The integers are normalised.
    pub normalized: bool,
}

impl Values {
    /// Number of elements.
    pub fn count(&self) -> usize {
        self.data.len().checked_div(self.components).unwrap_or(0)
    }

    /// The elements as fixed-size arrays (the caller has checked `components == N`).
    pub fn elements<const N: usize>(&self) -> impl Iterator<Item = [f64; N]> + '_ {
        self.data.chunks_exact(N).map(|c| std::array::from_fn(|i| c[i]))
    }
}

/// The bytes of one component type.
fn component_size(ct: ComponentType) -> usize {
    match ct {
        ComponentType::I8 | ComponentType::U8 => 1,
        ComponentType::I16 | ComponentType::U16 => 2,
        ComponentType::U32 | ComponentType::F32 => 4,
    }
}

/// Columns and rows of an element type (vectors are one column).
fn shape(ty: Type) -> (usize, usize) {
    match ty {
        Type::Scalar => (1, 1),
        Type::Vec2 => (1, 2),
        Type::Vec3 => (1, 3),
        Type::Vec4 => (1, 4),
        Type::Mat2 => (2, 2),
        Type::Mat3 => (3, 3),
        Type::Mat4 => (4, 4),
    }
}

/// An element's layout: its size in bytes and each component's byte offset (matrix columns start on 4-byte
/// boundaries, glTF 2.0 §3.6.2.4).
#[derive(Debug, Clone)]
pub(crate) struct Layout {
    pub component_type: ComponentType,
    pub component_size: usize,
    pub offsets: Vec<usize>,
    pub size: usize,
}

impl Layout {
    /// The bytes an element needs up to its last component: the size without the last column's padding, which a
    /// buffer may leave out after the last element.
    pub fn extent(&self) -> usize {
        self.offsets.last().map_or(0, |o| o + self.component_size)
    }
}

impl Layout {
    pub fn of(ct: ComponentType, ty: Type) -> Self {
        let cs = component_size(ct);
        let (columns, rows) = shape(ty);
        let column_stride = if columns > 1 {
            (rows * cs).next_multiple_of(4)
        } else {
            rows * cs
        };
        let offsets = (0..columns)
            .flat_map(|c| (0..rows).map(move |r| c * column_stride + r * cs))
            .collect();
        Self {
            component_type: ct,
            component_size: cs,
            offsets,
            size: columns * column_stride,
        }
    }
}

/// The component type and element type of an accessor, or why they are invalid.
pub(crate) fn layout(accessor: &Accessor) -> Result<Layout, String> {
    let ct = match accessor.component_type {
        Checked::Valid(ct) => ct.0,
        Checked::Invalid => return Err("invalid componentType".into()),
    };
    let ty = match accessor.type_ {
        Checked::Valid(ty) => ty,
        Checked::Invalid => return Err("invalid type".into()),
    };
    Ok(Layout::of(ct, ty))
}

fn read_component(bytes: &[u8], ct: ComponentType, normalized: bool) -> f64 {
    let b = |i: usize| bytes.get(i).copied().unwrap_or(0);
    match (ct, normalized) {
        (ComponentType::F32, _) => f64::from(f32::from_le_bytes([b(0), b(1), b(2), b(3)])),
        (ComponentType::U32, _) => f64::from(u32::from_le_bytes([b(0), b(1), b(2), b(3)])),
        (ComponentType::U8, false) => f64::from(b(0)),
        (ComponentType::U8, true) => f64::from(b(0)) / 255.0,
        (ComponentType::I8, false) => f64::from(b(0) as i8),
        (ComponentType::I8, true) => (f64::from(b(0) as i8) / 127.0).max(-1.0),
        (ComponentType::U16, false) => f64::from(u16::from_le_bytes([b(0), b(1)])),
        (ComponentType::U16, true) => f64::from(u16::from_le_bytes([b(0), b(1)])) / 65535.0,
        (ComponentType::I16, false) => f64::from(i16::from_le_bytes([b(0), b(1)])),
        (ComponentType::I16, true) => (f64::from(i16::from_le_bytes([b(0), b(1)])) / 32767.0).max(-1.0),
    }
}

/// The bytes of a buffer view, checked to lie inside its buffer, and its byte stride (if any).
pub(crate) fn view_bytes<'b>(
    root: &Root,
    buffers: &'b [Vec<u8>],
    view: usize,
) -> Result<(&'b [u8], Option<usize>), String> {
    let v = root
        .buffer_views
        .get(view)
        .ok_or(format!("bufferView {view} does not exist"))?;
    let buffer = buffers.get(v.buffer.value()).ok_or(format!(
        "bufferView {view} refers to missing buffer {}",
        v.buffer.value()
    ))?;
    let offset = usize::try_from(v.byte_offset.map_or(0, |o| o.0)).map_err(|_| "byteOffset overflows")?;
    let length = usize::try_from(v.byte_length.0).map_err(|_| "byteLength overflows")?;
    let end = offset
        .checked_add(length)
        .ok_or(format!("bufferView {view}: byteOffset + byteLength overflows"))?;
    let bytes = buffer.get(offset..end).ok_or(format!(
        "bufferView {view} spans bytes {offset}..{end}, past the end of buffer {} ({} bytes)",
        v.buffer.value(),
        buffer.len()
    ))?;
    Ok((bytes, v.byte_stride.map(|s| s.0)))
}

/// The byte range of `count` elements of `size` bytes, `stride` apart, starting at `offset`, checked against a
/// view of `view_len` bytes.
fn element_span(count: usize, size: usize, stride: usize, offset: usize, view_len: usize) -> Result<(), String> {
    if count == 0 {
        return Ok(());
    }
    let end = (count - 1)
        .checked_mul(stride)
        .and_then(|x| x.checked_add(offset))
        .and_then(|x| x.checked_add(size))
        .ok_or(format!("{count} elements: the byte range overflows"))?;
    if end > view_len {
        return Err(format!(
            "{count} elements need bytes up to {end} but the buffer view has {view_len}"
        ));
    }
    Ok(())
}

/// Reads accessor `index` of `root`. Every range is checked before anything is read and the output is charged to
/// `budget` first, so an absurd count fails cleanly instead of allocating.
pub(crate) fn read(
    root: &Root,
    buffers: &[Vec<u8>],
    index: usize,
    budget: &mut MemoryBudget,
) -> Result<Values, Problem> {
    let at = format!("accessors[{index}]");
    let fail = |reason: String| Problem::data(at.clone(), reason);
    let accessor = root.accessors.get(index).ok_or_else(|| fail("does not exist".into()))?;
    let layout = layout(accessor).map_err(fail)?;
    let count = usize::try_from(accessor.count.0).map_err(|_| fail("count overflows".into()))?;
    if count == 0 {
        return Err(fail("count is 0".into()));
    }
    let components = layout.offsets.len();
    let normalized = accessor.normalized;
    if normalized && matches!(layout.component_type, ComponentType::F32 | ComponentType::U32) {
        return Err(fail("normalized is set on a float or 32-bit integer accessor".into()));
    }
    let mut data = Vec::new();
    match accessor.buffer_view {
        Some(view) => {
            let (bytes, stride) = view_bytes(root, buffers, view.value()).map_err(fail)?;
            let stride = stride.unwrap_or(layout.size);
            if stride < layout.size {
                return Err(fail(format!(
                    "byteStride {stride} is smaller than the element size {}",
                    layout.size
                )));
            }
            let offset = usize::try_from(accessor.byte_offset.map_or(0, |o| o.0))
                .map_err(|_| fail("byteOffset overflows".into()))?;
            element_span(count, layout.extent(), stride, offset, bytes.len()).map_err(fail)?;
            budget.charge_elements(accessor.count.0, 8 * components as u64, &at)?;
            data.reserve_exact(count * components);
            for i in 0..count {
                let start = offset + i * stride;
                let element = &bytes[start..start + layout.extent()];
                for &o in &layout.offsets {
                    data.push(read_component(&element[o..], layout.component_type, normalized));
                }
            }
        }
        None => {
            budget.charge_elements(accessor.count.0, 8 * components as u64, &at)?;
            data.resize(count * components, 0.0);
        }
    }
    if let Some(sparse) = &accessor.sparse {
        apply_sparse(root, buffers, sparse, &layout, count, normalized, &mut data)
            .map_err(|r| fail(format!("sparse: {r}")))?;
    }
    Ok(Values {
        components,
        data,
        component_type: layout.component_type,
        normalized,
    })
}

fn apply_sparse(
    root: &Root,
    buffers: &[Vec<u8>],
    sparse: &gltf::json::accessor::sparse::Sparse,
    layout: &Layout,
    count: usize,
    normalized: bool,
    data: &mut [f64],
) -> Result<(), String> {
    let n = usize::try_from(sparse.count.0).map_err(|_| "count overflows")?;
    if n == 0 || n > count {
        return Err(format!("count {n} is not in 1..={count}"));
    }
    let index_type = match sparse.indices.component_type {
        Checked::Valid(t) => t.0,
        Checked::Invalid => return Err("invalid indices componentType".into()),
    };
    let index_size = component_size(index_type);
    let (ibytes, _) = view_bytes(root, buffers, sparse.indices.buffer_view.value())?;
    let ioffset = usize::try_from(sparse.indices.byte_offset.0).map_err(|_| "indices byteOffset overflows")?;
    element_span(n, index_size, index_size, ioffset, ibytes.len()).map_err(|e| format!("indices: {e}"))?;
    let (vbytes, _) = view_bytes(root, buffers, sparse.values.buffer_view.value())?;
    let voffset = usize::try_from(sparse.values.byte_offset.0).map_err(|_| "values byteOffset overflows")?;
    element_span(n, layout.extent(), layout.size, voffset, vbytes.len()).map_err(|e| format!("values: {e}"))?;
    let components = layout.offsets.len();
    let mut previous: Option<usize> = None;
    for k in 0..n {
        let target = read_component(&ibytes[ioffset + k * index_size..], index_type, false) as usize;
        if target >= count {
            return Err(format!("index {target} is beyond the accessor's {count} elements"));
        }
        if previous.is_some_and(|p| target <= p) {
            return Err(format!("indices are not strictly increasing at {k}"));
        }
        previous = Some(target);
        let start = voffset + k * layout.size;
        let element = &vbytes[start..start + layout.extent()];
        for (c, &o) in layout.offsets.iter().enumerate() {
            data[target * components + c] = read_component(&element[o..], layout.component_type, normalized);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matrix_columns_of_small_components_are_padded_to_four_bytes() {
        let m3 = Layout::of(ComponentType::U8, Type::Mat3);
        assert_eq!(m3.size, 12);
        assert_eq!(m3.offsets, vec![0, 1, 2, 4, 5, 6, 8, 9, 10]);
        let m2 = Layout::of(ComponentType::I16, Type::Mat2);
        assert_eq!((m2.size, m2.offsets.clone()), (8, vec![0, 2, 4, 6]));
        assert_eq!(Layout::of(ComponentType::U16, Type::Vec3).size, 6);
    }

    #[test]
    fn normalised_integers_map_to_the_unit_range() {
        assert_eq!(read_component(&[255], ComponentType::U8, true), 1.0);
        assert_eq!(read_component(&[0x80], ComponentType::I8, true), -1.0);
        assert_eq!(read_component(&[0xff, 0x7f], ComponentType::I16, true), 1.0);
        assert_eq!(read_component(&[7, 0, 0, 0], ComponentType::U32, false), 7.0);
    }

    #[test]
    fn element_spans_past_the_view_or_overflowing_are_refused() {
        assert!(element_span(3, 12, 12, 0, 36).is_ok());
        assert!(element_span(4, 12, 12, 0, 36).is_err());
        assert!(element_span(usize::MAX, 12, 12, 0, 36).is_err());
        assert!(element_span(2, 12, 16, 8, 36).is_ok());
        assert!(element_span(2, 12, 16, 9, 36).is_err());
    }
}
