// Hand-written POV-Ray 3.7 transcription of tinted-sheets.json (not exported).
#version 3.7;
#ifndef (K) #declare K = 1; #end
global_settings { assumed_gamma 1.0 max_trace_level 5 adc_bailout 0 ambient_light rgb <0.3,0.3,0.3>/K }
camera { perspective location <0,3.2,5.5> right -x*160/120 up y sky y angle 50 look_at <0,0.5,-0.3> }
background { rgb <0.05,0.05,0.08>/K }
light_source { <1,6,2> color rgb <1,1,1>/K }
light_source { <-4,4,3> color rgb <0.3,0.25,0.2>/K }
plane { <0,1,0>, 0
  texture { pigment { rgb <0.7,0.7,0.7> } finish { ambient rgb <0.1,0.1,0.1>/<0.7,0.7,0.7> diffuse 1 } } }
// red filter sheet: P = <1,0.3,0.2>, rho_d = 0.25 P, rho_a = 0.05 P
mesh {
  triangle { <-1.7,1.0,-1.0>, <0.1,1.2,-1.0>, <0.1,1.4,0.6> }
  triangle { <-1.7,1.0,-1.0>, <0.1,1.4,0.6>, <-1.7,1.2,0.6> }
  texture { pigment { rgbft <1,0.3,0.2,0.8,0> } finish { ambient 0.05 diffuse 0.25 phong 0.4 phong_size 20 } }
  interior { ior 1 } }
// blue transmit sheet: P = <0.2,0.4,1>, rho_d = 0.3 P
mesh {
  triangle { <-0.3,0.7,-1.4>, <1.6,0.7,-1.4>, <1.6,0.9,0.2> }
  triangle { <-0.3,0.7,-1.4>, <1.6,0.9,0.2>, <-0.3,0.9,0.2> }
  texture { pigment { rgbft <0.2,0.4,1,0,0.6> } finish { ambient 0 diffuse 0.3 } }
  interior { ior 1 } }
// green rgbft ball: P = <0.3,1,0.4>, rho_d = 0.5 P, rho_a = 0.1 P
sphere { <1.3,0.45,1.0>, 0.45
  texture { pigment { rgbft <0.3,1,0.4,0.4,0.3> } finish { ambient 0.1 diffuse 0.5 phong 0.3 phong_size 40 } }
  interior { ior 1 } }
