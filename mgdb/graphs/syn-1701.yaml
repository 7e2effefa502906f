id: syn-1701
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.18515172734682264, volume: 0.10424162090513162,
  height: 0.7359307359307359}
- {id: 1, label: LEG_B, length: 0.27113473665008564, volume: 0.26065139178185953,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.03024477176849307, volume: 0.04563529634538913, height: 0.7597402597402597}
- {id: 3, label: HEAD_UPARM, length: 0.08875614796938218, volume: 0.16067032758947172,
  height: 0.8961038961038961}
- {id: 4, label: LOWBODY, length: 0.0691384731458116, volume: 0.12980496118159443,
  height: 0.6493506493506493}
- {id: 5, label: LEG_A, length: 0.267370858341245, volume: 0.23054345767847004, height: 0.26785714285714285}
- {id: 6, label: ARM_A, length: 0.08820328477816003, volume: 0.0684529445180837, height: 0.70995670995671}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
