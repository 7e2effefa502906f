id: syn-0946
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.18564353467370864, volume: 0.10832738944365192,
  height: 0.7360038610038611}
- {id: 1, label: BODY, length: 0.07744255063770146, volume: 0.15183666191155493, height: 0.6765765765765764}
- {id: 2, label: LEG_B, length: 0.2607669515486404, volume: 0.2831669044222539, height: 0.29054054054054057}
- {id: 3, label: HEAD, length: 0.08498716102566738, volume: 0.12179029957203995, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.2090660604896889, volume: 0.22655135520684735, height: 0.45056899004267437}
- {id: 5, label: ARM_A, length: 0.18209374162459316, volume: 0.10832738944365192,
  height: 0.7372372372372372}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
