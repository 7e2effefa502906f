id: syn-0064
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1598751455251338, volume: 0.09640265067844747, height: 0.6643002028397567}
- {id: 1, label: LOWBODY, length: 0.07591306298651491, volume: 0.1844430419690754,
  height: 0.6757164404223227}
- {id: 2, label: HEAD, length: 0.080108862854942, volume: 0.10934048595771538, height: 0.9117647058823528}
- {id: 3, label: BODY, length: 0.023674835679935374, volume: 0.028400126222783217,
  height: 0.7941176470588237}
- {id: 4, label: LEG_B, length: 0.23842104362569297, volume: 0.24944777532344586,
  height: 0.3872549019607842}
- {id: 5, label: ARM_A, length: 0.16122089252734018, volume: 0.08109813821394762,
  height: 0.9433551198257081}
- {id: 6, label: LEG_A, length: 0.26078615680044087, volume: 0.25086778163458506,
  height: 0.2624777183600713}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
