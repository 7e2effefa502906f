id: syn-3349
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.20338164141269804, volume: 0.232628581813776, height: 0.38672699849170433}
- {id: 1, label: LOWBODY, length: 0.0721949861528061, volume: 0.184164293935906, height: 0.6411764705882352}
- {id: 2, label: ARM_B, length: 0.1986354542915837, volume: 0.10129036166474831, height: 0.906764705882353}
- {id: 3, label: LEG_A, length: 0.23153089165929555, volume: 0.24141273399163993,
  height: 0.28187274909963983}
- {id: 4, label: BODY, length: 0.016439719487771388, volume: 0.012903616647482886,
  height: 0.7470588235294118}
- {id: 5, label: HEAD, length: 0.0845796901954986, volume: 0.12509844308475193, height: 0.8588235294117647}
- {id: 6, label: ARM_A, length: 0.1932376168003468, volume: 0.10250196886169506, height: 0.6284829721362231}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
