id: syn-4211
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 90
nodes:
- {id: 0, label: LEG_B, length: 0.2235417179916348, volume: 0.19064511890684538, height: 0.28878528878528886}
- {id: 1, label: LOWBODY, length: 0.10161582369826966, volume: 0.28379976350019714,
  height: 0.7097445038621508}
- {id: 2, label: ARM_B, length: 0.16703751156087715, volume: 0.10787018788595455,
  height: 0.7716450216450217}
- {id: 3, label: LEG_A, length: 0.22410421485309887, volume: 0.19498094862698728,
  height: 0.27469820152746977}
- {id: 4, label: BODY, length: 0.029771863375412502, volume: 0.04230718696623309,
  height: 0.8505050505050503}
- {id: 5, label: HEAD, length: 0.05888794133038577, volume: 0.10734463276836159, height: 0.9523007856341189}
- {id: 6, label: ARM_A, length: 0.19504092719032132, volume: 0.0730521613454211, height: 0.8924963924963925}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
