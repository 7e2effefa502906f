id: syn-4587
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2175
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2175
nodes:
- {id: 0, label: LEG_A, length: 0.2146403323319281, volume: 0.16188594984541396, height: 0.21141921141921147}
- {id: 1, label: BODY_LEGS, length: 0.1378430132419834, volume: 0.3453280659567159,
  height: 0.6035353535353535}
- {id: 2, label: LEG_B, length: 0.21936034185088468, volume: 0.15999656475437996,
  height: 0.20966420966420968}
- {id: 3, label: ARM_A, length: 0.21031887401701432, volume: 0.09987976640329783,
  height: 0.8681621408894136}
- {id: 4, label: BODY, length: 0.014462163387622398, volume: 0.017347990381312264,
  height: 0.7575757575757576}
- {id: 5, label: HEAD, length: 0.0789277444734581, volume: 0.1278770182068018, height: 0.8506493506493507}
- {id: 6, label: ARM_B, length: 0.1244475306971091, volume: 0.08768464445207833, height: 0.686261107313739}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
