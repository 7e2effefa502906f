id: syn-4467
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1275
nodes:
- {id: 0, label: ARM_A, length: 0.11955356809245447, volume: 0.08847115633353454,
  height: 0.7062818336162987}
- {id: 1, label: BODY, length: 0.026071278817444612, volume: 0.03224971975510908,
  height: 0.7338709677419354}
- {id: 2, label: HEAD, length: 0.10387370622748908, volume: 0.16021384840907132, height: 0.8790322580645162}
- {id: 3, label: LEG_A, length: 0.24589287497481008, volume: 0.2484263171509873, height: 0.26068376068376065}
- {id: 4, label: LOWBODY, length: 0.0349247581342663, volume: 0.05320341467620937,
  height: 0.6118279569892473}
- {id: 5, label: LOWBODY, length: 0.022881832949052855, volume: 0.02474777959817194,
  height: 0.6827956989247312}
- {id: 6, label: ARM_B, length: 0.13143344023332773, volume: 0.10899370526860395,
  height: 0.6774193548387097}
- {id: 7, label: LEG_B, length: 0.24084476860940823, volume: 0.23135293610416488,
  height: 0.2760825341470503}
- {id: 8, label: LOWBODY, length: 0.0745237719617465, volume: 0.052341122704147626,
  height: 0.5752688172043011}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
