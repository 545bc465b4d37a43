// Hand-written POV-Ray 3.7 transcription of absorption-pair.json (not exported).
#version 3.7;
#ifndef (K) #declare K = 1; #end
global_settings { assumed_gamma 1.0 max_trace_level 6 adc_bailout 0 ambient_light rgb <0.25,0.25,0.25>/K }
camera { perspective location <0,1.8,5.5> right -x*160/120 up y sky y angle 45 look_at <0,0.9,0> }
background { rgb <0.3,0.3,0.3>/K }
light_source { <2,7,3> color rgb <1.2,1.2,1.2>/K }
plane { <0,1,0>, 0
  texture { pigment { rgb <0.75,0.75,0.75> } finish { ambient rgb <0.1,0.1,0.1>/<0.75,0.75,0.75> diffuse 1 } } }
plane { <0,0,1>, -2.5
  texture { pigment { rgb <0.5,0.5,0.7> } finish { ambient rgb <0.08,0.08,0.12>/<0.5,0.5,0.7> diffuse 1 } } }
sphere { <0,0.4,-1.6>, 0.4
  texture { pigment { rgb <0.1,0.6,0.1> } finish { ambient rgb <0.02,0.1,0.02>/<0.1,0.6,0.1> diffuse 1 } } }
sphere { <-1.0,1.0,0>, 1.0
  texture { pigment { rgbft <1,1,1,0,1> } finish { ambient 0 diffuse 0 phong 0.6 phong_size 40 } }
  interior { ior 1 fade_distance 0.7 fade_power 2 fade_color rgb <0.9,0.4,0.2> } }
sphere { <1.1,0.8,0.4>, 0.8
  texture { pigment { rgbft <0.8,1,0.9,0.2,0.8> } finish { ambient 0 diffuse 0 reflection { rgb <0.05,0.05,0.05> } } }
  interior { ior 1.4 fade_distance 1.0 fade_power 1000 fade_color rgb <0.3,0.6,0.95> } }
