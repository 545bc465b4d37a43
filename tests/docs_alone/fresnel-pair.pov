// Hand-written POV-Ray 3.7 transcription of fresnel-pair.json (not exported).
#version 3.7;
#ifndef (K) #declare K = 1; #end
global_settings { assumed_gamma 1.0 max_trace_level 7 adc_bailout 0 ambient_light rgb <0.2,0.2,0.2>/K }
camera { perspective location <0.5,1.4,5> right -x*160/120 up y sky y angle 48 look_at <0,0.8,0> }
background { rgb <0.2,0.25,0.35>/K }
light_source { <3,5,4> color rgb <1,1,1>/K }
plane { <0,1,0>, 0
  texture { pigment { rgb <0.6,0.6,0.5> } finish { ambient rgb <0.12,0.12,0.1>/<0.6,0.6,0.5> diffuse 1 } } }
plane { <0,0,1>, -3
  texture { pigment { rgb <0.7,0.55,0.15> } finish { ambient rgb <0.1,0.08,0.02>/<0.7,0.55,0.15> diffuse 1 } } }
plane { <1,0,0>, -3
  texture { pigment { rgb <0.1,0.5,0.6> } finish { ambient rgb <0.02,0.08,0.1>/<0.1,0.5,0.6> diffuse 1 } } }
sphere { <0.3,0.5,-2>, 0.5
  texture { pigment { rgb <0.85,0.15,0.12> } finish { ambient rgb <0.15,0.03,0.03>/<0.85,0.15,0.12> diffuse 1 } } }
sphere { <-0.8,0.8,0.3>, 0.8
  texture { pigment { rgbft <1,1,1,0,1> }
            finish { ambient 0 diffuse 0 phong 0.5 phong_size 50
                     reflection { rgb <0,0,0>, rgb <1,1,1> fresnel on } conserve_energy } }
  interior { ior 1.5 } }
sphere { <1.1,0.6,0.6>, 0.6
  texture { pigment { rgbft <0.6,0.8,1,0.9,0> }
            finish { ambient 0 diffuse 0 reflection { rgb <0.02,0.02,0.02>, rgb <0.9,0.9,0.9> fresnel on } } }
  interior { ior 1.33 } }
