"""The field PLM of the paper (section 5): templates, orientation, strands, rows, vitality, plants.

Modules (one per step of the paper):

* :mod:`.matching` - crop templates and texture matching (sec. 5.1); the crop parameters
  themselves live in the registry :mod:`farm_pipeline.core.croptable`
* :mod:`.orientation` - orientation map after Chai et al. 2012 (sec. 5.2.1)
* :mod:`.strands` - arc-sampling strand tracer, eq. (3) (sec. 5.2.1; reused by roads, sec. 6.2)
* :mod:`.deform` - strand deformation, eq. (4) (sec. 5.2.2)
* :mod:`.dense` - iterative dense sampling (sec. 5.2.2)
* :mod:`.vitality` - Grundland & Dodgson's Decolorize vitality map (sec. 5.3)
* :mod:`.placement` - crop instances along the rows (sec. 5.2.2, 5.3)
* :mod:`.layout` - all steps for every field of a tile (eq. 2)
* :mod:`.region_fields` - fields merged across tile seams, one decision per field (issue 16)
"""

from farm_pipeline.fields.orientation import orientation_field
from farm_pipeline.fields.strands import StrandParams, trace_strands

__all__ = ["orientation_field", "trace_strands", "StrandParams"]
