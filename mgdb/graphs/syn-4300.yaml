id: syn-4300
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:90
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 90
nodes:
- {id: 0, label: HEAD, length: 0.07417943574202279, volume: 0.13091380427738172, height: 0.9558823529411766}
- {id: 1, label: ARM_A, length: 0.1334757862585739, volume: 0.08088139987038237, height: 0.7492997198879551}
- {id: 2, label: BODY, length: 0.029766170450943222, volume: 0.025793907971484124,
  height: 0.8529411764705881}
- {id: 3, label: ARM_B, length: 0.19831414370780207, volume: 0.10771224886584575,
  height: 0.7568933823529411}
- {id: 4, label: BODY_LEGS, length: 0.11790081223186451, volume: 0.3128969539857421,
  height: 0.6838235294117647}
- {id: 5, label: LEG_B, length: 0.2450425140493177, volume: 0.17770576798444587, height: 0.25919117647058815}
- {id: 6, label: LEG_A, length: 0.2013211375594759, volume: 0.16409591704471807, height: 0.3230698529411764}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
