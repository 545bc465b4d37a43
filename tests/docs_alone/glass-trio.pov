// Hand-written POV-Ray 3.7 transcription of glass-trio.json (not exported).
// The scene has supersampling 2: render at 320x240 with -A and box-average 2x2 blocks (run.sh does).
// K: light scale (lights, ambient_light and background are divided by K); pass Declare=K=...
#version 3.7;
#ifndef (K) #declare K = 1; #end
global_settings { assumed_gamma 1.0 max_trace_level 8 adc_bailout 0 ambient_light rgb <0.25,0.25,0.25>/K }
camera { perspective location <0,1.5,5> right -x*160/120 up y sky y angle 45 look_at <0,0.8,0> }
background { rgb <0.1,0.12,0.2>/K }
light_source { <4,6,5> color rgb <1.1,1.05,1.0>/K }
light_source { <-5,3,4> color rgb <0.3,0.3,0.35>/K fade_distance 6 fade_power 2 }
plane { <0,1,0>, 0
  texture { pigment { rgb <0.6,0.6,0.55> } finish { ambient rgb <0.1,0.1,0.1>/<0.6,0.6,0.55> diffuse 1 } } }
plane { <0,0,1>, -3
  texture { pigment { rgb <0.3,0.5,0.7> } finish { ambient rgb <0.06,0.1,0.14>/<0.3,0.5,0.7> diffuse 1 } } }
sphere { <-1.2,0.6,-1.5>, 0.6
  texture { pigment { rgb <0.8,0.15,0.1> } finish { ambient rgb <0.15,0.03,0.03>/<0.8,0.15,0.1> diffuse 1 phong 0.5 phong_size 30 } } }
sphere { <1.0,0.5,-2.0>, 0.5
  texture { pigment { rgb <0.1,0.7,0.2> } finish { ambient rgb <0.02,0.14,0.04>/<0.1,0.7,0.2> diffuse 1 } } }
sphere { <0,0.9,0.5>, 0.9
  texture { pigment { rgbft <1,1,1,0,0.92> } finish { ambient 0 diffuse 0 phong 0.7 phong_size 60 reflection { rgb <0.08,0.08,0.08> } } }
  interior { ior 1.5 } }
