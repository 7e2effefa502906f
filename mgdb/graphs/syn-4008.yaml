id: syn-4008
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 690
nodes:
- {id: 0, label: LEG_B, length: 0.23217644285432693, volume: 0.22098827052657846,
  height: 0.3266339869281046}
- {id: 1, label: LEG_A, length: 0.24769840841318033, volume: 0.23558772148739704,
  height: 0.33500921736215855}
- {id: 2, label: BODY, length: 0.09121874343875037, volume: 0.2231095582730222, height: 0.8017429193899781}
- {id: 3, label: ARM_B, length: 0.15686556504559612, volume: 0.10157224856501122,
  height: 0.7410130718954248}
- {id: 4, label: ARM_A, length: 0.17314404420386453, volume: 0.09183928125779885,
  height: 0.7383107088989442}
- {id: 5, label: HEAD, length: 0.09889679604428167, volume: 0.12690291989019215, height: 0.9203431372549018}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
