id: syn-1743
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18633547907088682, volume: 0.09568021892103207,
  height: 0.7458553791887128}
- {id: 1, label: HEAD, length: 0.07718037573580312, volume: 0.11444487881157155, height: 0.904761904761905}
- {id: 2, label: LOWBODY, length: 0.07792049493740813, volume: 0.1828577013291634,
  height: 0.6194003527336861}
- {id: 3, label: BODY, length: 0.025325899217412243, volume: 0.04075449569976544,
  height: 0.7767195767195769}
- {id: 4, label: ARM_A, length: 0.17468596083311702, volume: 0.08405003909304144,
  height: 0.9407407407407409}
- {id: 5, label: LEG_B, length: 0.22684035684485937, volume: 0.23846755277560594,
  height: 0.2529672529672529}
- {id: 6, label: LEG_A, length: 0.23171143336051328, volume: 0.2437451133698202, height: 0.26375661375661374}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
