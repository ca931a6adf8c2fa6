<?xml version="1.0" encoding="UTF-8"?>
<Transmittal format="sedris-light/1" name="aggregate-example" srf="LOCAL_SPACE_RECTANGULAR_3D">
  <Colour_Table_Library>
    <Colour_Table_Group id="aggregate-palette" primary_table_index="1" table_size="2">
      <Colour_Table>
        <Primitive_Colour>
          <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="0.0" green="0.9" blue="0.45"/>
        </Primitive_Colour>
        <Primitive_Colour>
          <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.05" blue="0.05"/>
        </Primitive_Colour>
      </Colour_Table>
    </Colour_Table_Group>
  </Colour_Table_Library>
  <Union_Of_Geometry_Hierarchy id="threshold-09">
    <Point id="bar-0">
      <Location_3D coordinates="0.0 -6.0 0.05"/>
      <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="10000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
        <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.0" invisible_behind="SE_FALSE">
          <Lobe_Data horizontal_width="3.141592653589793" vertical_width="3.141592653589793">
            <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545738 0.0 0.052335956242943835"/>
            <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
          </Lobe_Data>
        </Pyramid_Directional_Light>
      </Light_Rendering_Properties>
      <Colour_Index associations="aggregate-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
      <Colour_Index associations="aggregate-palette" colour_mapping="Secondary_Light_Rendering_Behaviour" index="2" intensity_level="1.0"/>
    </Point>
    <Union_Of_Primitive_Geometry id="threshold-09-centre">
      <Point id="bar-1">
        <Location_3D coordinates="0.0 -3.0 0.05"/>
        <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="10000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
          <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.0" invisible_behind="SE_FALSE">
            <Lobe_Data horizontal_width="3.141592653589793" vertical_width="3.141592653589793">
              <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545738 0.0 0.052335956242943835"/>
              <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
            </Lobe_Data>
          </Pyramid_Directional_Light>
        </Light_Rendering_Properties>
        <Colour_Index associations="aggregate-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
        <Colour_Index associations="aggregate-palette" colour_mapping="Secondary_Light_Rendering_Behaviour" index="2" intensity_level="1.0"/>
      </Point>
      <Point id="bar-2">
        <Location_3D coordinates="0.0 0.0 0.05"/>
        <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="10000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
          <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.0" invisible_behind="SE_FALSE">
            <Lobe_Data horizontal_width="3.141592653589793" vertical_width="3.141592653589793">
              <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545738 0.0 0.052335956242943835"/>
              <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
            </Lobe_Data>
          </Pyramid_Directional_Light>
        </Light_Rendering_Properties>
        <Colour_Index associations="aggregate-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
        <Colour_Index associations="aggregate-palette" colour_mapping="Secondary_Light_Rendering_Behaviour" index="2" intensity_level="1.0"/>
      </Point>
      <Point id="bar-3">
        <Location_3D coordinates="0.0 3.0 0.05"/>
        <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="10000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
          <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.0" invisible_behind="SE_FALSE">
            <Lobe_Data horizontal_width="3.141592653589793" vertical_width="3.141592653589793">
              <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545738 0.0 0.052335956242943835"/>
              <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
            </Lobe_Data>
          </Pyramid_Directional_Light>
        </Light_Rendering_Properties>
        <Colour_Index associations="aggregate-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
        <Colour_Index associations="aggregate-palette" colour_mapping="Secondary_Light_Rendering_Behaviour" index="2" intensity_level="1.0"/>
      </Point>
    </Union_Of_Primitive_Geometry>
    <Point id="bar-4">
      <Location_3D coordinates="0.0 6.0 0.05"/>
      <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.5" light_extinguishing_range="10000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="10000.0">
        <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.0" invisible_behind="SE_FALSE">
          <Lobe_Data horizontal_width="3.141592653589793" vertical_width="3.141592653589793">
            <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545738 0.0 0.052335956242943835"/>
            <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
          </Lobe_Data>
        </Pyramid_Directional_Light>
      </Light_Rendering_Properties>
      <Colour_Index associations="aggregate-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
      <Colour_Index associations="aggregate-palette" colour_mapping="Secondary_Light_Rendering_Behaviour" index="2" intensity_level="1.0"/>
    </Point>
  </Union_Of_Geometry_Hierarchy>
  <Point id="wind-cone-obstacle">
    <Location_3D coordinates="150.0 -80.0 6.0"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="2.0" light_extinguishing_range="5000.0" random_area_light="SE_FALSE" active_light_value="SE_TRUE" candela_value="32.0"/>
    <Inline_Colour colour_mapping="Primary_Light_Rendering_Behaviour">
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="0.0" blue="0.0"/>
      </Primitive_Colour>
    </Inline_Colour>
  </Point>
</Transmittal>
