// Hand-written POV-Ray 3.7 transcription of nested-bubbles.json (not exported).
#version 3.7;
#ifndef (K) #declare K = 1; #end
global_settings { assumed_gamma 1.0 max_trace_level 10 adc_bailout 0 ambient_light rgb <0.2,0.2,0.2>/K }
camera { perspective location <0,1.3,5> right -x*160/120 up y sky y angle 50 look_at <0,1.0,0> }
background { rgb <0.15,0.15,0.2>/K }
light_source { <-3,6,4> color rgb <1,1,1>/K }
plane { <0,1,0>, 0
  texture { pigment { rgb <0.7,0.65,0.6> } finish { ambient rgb <0.1,0.1,0.1>/<0.7,0.65,0.6> diffuse 1 } } }
plane { <0,0,1>, -3
  texture { pigment { rgb <0.8,0.25,0.35> } finish { ambient rgb <0.12,0.04,0.06>/<0.8,0.25,0.35> diffuse 1 } } }
sphere { <-1.1,1.0,0>, 1.0
  texture { pigment { rgbft <1,1,1,0,0.95> } finish { ambient 0 diffuse 0 phong 0.5 phong_size 40 reflection { rgb <0.05,0.05,0.05> } } }
  interior { ior 1.5 fade_distance 2.0 fade_power 2 fade_color rgb <0.6,0.9,1.0> } }
sphere { <-1.0,1.1,0.2>, 0.5
  texture { pigment { rgbft <1,1,1,0,1> } finish { ambient 0 diffuse 0 } }
  interior { ior 1 } }
sphere { <1.1,0.9,0>, 0.9
  texture { pigment { rgbft <0.85,0.95,1,1,0> }
            finish { ambient 0 diffuse 0 reflection { rgb <0,0,0>, rgb <1,1,1> fresnel on } conserve_energy } }
  interior { ior 1.33 } }
sphere { <1.1,0.9,0.15>, 0.45
  texture { pigment { rgbft <1,1,1,0,1> }
            finish { ambient 0 diffuse 0 reflection { rgb <0,0,0>, rgb <1,1,1> fresnel on } conserve_energy } }
  interior { ior 2.0 } }
