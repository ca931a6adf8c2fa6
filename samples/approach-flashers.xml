<?xml version='1.0' encoding='UTF-8'?>
<Transmittal format="sedris-light/1" name="approach-flashers" srf="LOCAL_SPACE_RECTANGULAR_3D">
  <Point id="sfl-01">
    <Location_3D coordinates="-300.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.0" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-02">
    <Location_3D coordinates="-270.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.04" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-03">
    <Location_3D coordinates="-240.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.08" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-04">
    <Location_3D coordinates="-210.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.12" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-05">
    <Location_3D coordinates="-180.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.16" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-06">
    <Location_3D coordinates="-150.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.2" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-07">
    <Location_3D coordinates="-120.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.24" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-08">
    <Location_3D coordinates="-90.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.28" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-09">
    <Location_3D coordinates="-60.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.32" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Point id="sfl-10">
    <Location_3D coordinates="-30.0 0.0 0.5"/>
    <Light_Rendering_Properties display_type="SE_PTLTDISPTYP_RASTER" light_diameter="0.3" light_extinguishing_range="20000.0" active_light_value="SE_TRUE" candela_value="20000.0">
      <Pyramid_Directional_Light use_full_intensity="SE_FALSE" minimum_colour_intensity="0.1" invisible_behind="SE_TRUE">
        <Lobe_Data horizontal_width="0.5235987755982988" vertical_width="0.3490658503988659">
          <Reference_Vector vector_type="SE_REFVEC_LIGHT_DIRECTION" unit_vector="-0.9986295347545739 0.0 0.05233595624294384"/>
          <Reference_Vector vector_type="SE_REFVEC_VERTICAL_AXIS" unit_vector="0.0 0.0 1.0"/>
        </Lobe_Data>
      </Pyramid_Directional_Light>
      <Flashing_Light_Behaviour period="0.5" delay="0.36" duration="0.04"/>
    </Light_Rendering_Properties>
    <Colour_Index associations="airfield-palette" colour_mapping="Primary_Light_Rendering_Behaviour" index="1" intensity_level="1.0"/>
  </Point>
  <Colour_Table_Group id="airfield-palette" primary_table_index="1" table_size="2">
    <Colour_Table>
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="1.0" green="1.0" blue="1.0"/>
      </Primitive_Colour>
      <Primitive_Colour>
        <Emissive_Colour colour_model="SE_COLRMOD_RGB" red="0.0" green="0.9" blue="0.45"/>
      </Primitive_Colour>
    </Colour_Table>
  </Colour_Table_Group>
</Transmittal>
