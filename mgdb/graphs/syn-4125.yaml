id: syn-4125
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 1080
nodes:
- {id: 0, label: ARM_B, length: 0.18526280845175547, volume: 0.12109281794321167,
  height: 0.6879365079365077}
- {id: 1, label: BODY_LEGS, length: 0.23853905332030265, volume: 0.4719637318062515,
  height: 0.5266666666666667}
- {id: 2, label: LEG_B, length: 0.12546846523577723, volume: 0.06800286327845384,
  height: 0.18024691358024691}
- {id: 3, label: HEAD, length: 0.10051496291101467, volume: 0.13147220233834409, height: 0.8997222222222222}
- {id: 4, label: BODY, length: 0.02116787677433899, volume: 0.010737294201861133,
  height: 0.7748148148148147}
- {id: 5, label: LEG_A, length: 0.12854326744451186, volume: 0.06836077308518254,
  height: 0.18024691358024691}
- {id: 6, label: ARM_A, length: 0.13976815471472903, volume: 0.08530183727034121,
  height: 0.6664550264550265}
- {id: 7, label: LEG_A, length: 0.06073541114757006, volume: 0.043068480076354096,
  height: 0.026666666666666675}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 7]
