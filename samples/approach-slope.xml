<?xml version='1.0' encoding='UTF-8'?>
<Transmittal format="sedris-light/1" name="approach-slope" srf="LOCAL_SPACE_RECTANGULAR_3D">
  <Point id="papi-1">
    <Location_3D coordinates="300.0 -30.0 0.5"/>
    <Light_Rendering_Properties candela_value="20000.0">
      <Blend_Directional_Light upper_plane_angular_offset="0.04513323129985824" lower_plane_angular_offset="0.042133231299858236">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.2792526803190927">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Blend_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="papi-2">
    <Location_3D coordinates="300.0 -39.0 0.5"/>
    <Light_Rendering_Properties candela_value="20000.0">
      <Blend_Directional_Light upper_plane_angular_offset="0.04949655442984406" lower_plane_angular_offset="0.04649655442984406">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.2792526803190927">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Blend_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="papi-3">
    <Location_3D coordinates="300.0 -48.0 0.5"/>
    <Light_Rendering_Properties candela_value="20000.0">
      <Blend_Directional_Light upper_plane_angular_offset="0.05385987755982989" lower_plane_angular_offset="0.05085987755982989">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.2792526803190927">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Blend_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="papi-4">
    <Location_3D coordinates="300.0 -57.0 0.5"/>
    <Light_Rendering_Properties candela_value="20000.0">
      <Blend_Directional_Light upper_plane_angular_offset="0.058223200689815714" lower_plane_angular_offset="0.05522320068981571">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.2792526803190927">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Blend_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-1">
    <Location_3D coordinates="0.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-2">
    <Location_3D coordinates="60.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-3">
    <Location_3D coordinates="120.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-4">
    <Location_3D coordinates="180.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-5">
    <Location_3D coordinates="240.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-6">
    <Location_3D coordinates="300.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-7">
    <Location_3D coordinates="360.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="edge-8">
    <Location_3D coordinates="420.0 -23.0 0.3"/>
    <Light_Rendering_Properties candela_value="10000.0">
      <Cone_Directional_Light has_plane="SE_TRUE" plane_angular_offset="-0.017453292519943295" minimum_colour_intensity="0.15">
        <Lobe_Data horizontal_width="0.3490658503988659" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-1.0 0.0 0.0"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Cone_Directional_Light>
    </Light_Rendering_Properties>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
    <Inline_Colour colour_mapping="Secondary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.8" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
</Transmittal>
