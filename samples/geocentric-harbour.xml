<?xml version="1.0" encoding="UTF-8"?>
<Transmittal format="sedris-light/1" name="geocentric-harbour" srf="GEOCENTRIC_3D">
  <Point id="pier-head-port">
    <CC_3D_Location coordinates="3667038.56 657860.446 5159592.279"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.0" light_extinguishing_range="9260.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="120.0"/>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="pier-head-starboard">
    <CC_3D_Location coordinates="3667155.703 657805.262 5159516.567"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.0" light_extinguishing_range="9260.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="120.0"/>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="0.0" green="1.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="buoy-port-1">
    <CC_3D_Location coordinates="3666866.204 657314.358 5159773.237"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.0" light_extinguishing_range="5556.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="30.0"/>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="buoy-starboard-2">
    <CC_3D_Location coordinates="3667022.389 657240.765 5159672.294"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.0" light_extinguishing_range="5556.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="30.0"/>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="0.0" green="1.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="breakwater-yellow">
    <CC_3D_Location coordinates="3666911.543 658002.017 5159659.092"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.0" light_extinguishing_range="7408.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="50.0"/>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_HSV" hue="60.0" saturation="1.0" value="1.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
  <Point id="leading-front">
    <CC_3D_Location coordinates="3667172.367 658110.315 5159468.622"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="18520.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="5000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_TRUE" minimum_colour_intensity="0.0" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.06981317007977318" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.2368779866814923 -0.9222365240072706 0.3055627811313245"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.5736865979313697 0.10295372831579298 0.8125787452178459"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
    </Light_Rendering_Properties>
    <Colour_Index associations="harbour-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="leading-rear">
    <CC_3D_Location coordinates="3667278.574 658481.347 5159362.612"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="18520.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="8000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_TRUE" minimum_colour_intensity="0.0" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.06981317007977318" vertical_width="0.13962634015954636">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.23678280416818698 -0.9222568515161764 0.30557520102540936"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.573702103350714 0.1030115728136545 0.8125604669668737"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
    </Light_Rendering_Properties>
    <Colour_Index associations="harbour-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sector-white">
    <CC_3D_Location coordinates="3667355.478 658759.148 5159279.242"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="22224.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_TRUE" minimum_colour_intensity="0.0" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.05235987755982989" vertical_width="0.17453292519943295">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.2467616840584692 -0.9242114096162539 0.29144800842648616"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.5737137282405343 0.10305495859689033 0.8125467577542473"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
    </Light_Rendering_Properties>
    <Colour_Index associations="harbour-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sector-red">
    <CC_3D_Location coordinates="3667355.478 658759.148 5159279.242"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="16668.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_TRUE" minimum_colour_intensity="0.0" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.17453292519943295" vertical_width="0.17453292519943295">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.3335871909113528 -0.8766441372493534 0.3467198331307418"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.5737137282405343 0.10305495859689033 0.8125467577542473"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
    </Light_Rendering_Properties>
    <Colour_Index associations="harbour-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="2" intensity_level="1.0"/>
  </Point>
  <Point id="sector-green">
    <CC_3D_Location coordinates="3667355.478 658759.148 5159279.242"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="16668.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_TRUE" minimum_colour_intensity="0.0" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.17453292519943295" vertical_width="0.17453292519943295">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.1567637377683532 -0.9598967533304389 0.23242924400035733"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.5737137282405343 0.10305495859689033 0.8125467577542473"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
    </Light_Rendering_Properties>
    <Colour_Index associations="harbour-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="3" intensity_level="1.0"/>
  </Point>
  <Colour_Table_Group id="harbour-palette" primary_table_index="1" table_size="3">
    <Colour_Table>
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="0.0" green="1.0" blue="0.0"/>
      </Primitive_Colour>
    </Colour_Table>
  </Colour_Table_Group>
</Transmittal>
