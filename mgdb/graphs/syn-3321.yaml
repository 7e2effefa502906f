id: syn-3321
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1677901735472508, volume: 0.08059335396834665, height: 0.6817085284518234}
- {id: 1, label: HEAD, length: 0.07686443950129071, volume: 0.11913800151842548, height: 0.9130315500685873}
- {id: 2, label: BODY, length: 0.023860536899997568, volume: 0.02388600128482158,
  height: 0.7958847736625516}
- {id: 3, label: LOWBODY, length: 0.08526423241932558, volume: 0.2109443438649769,
  height: 0.6723822588020119}
- {id: 4, label: ARM_A, length: 0.15492623793357985, volume: 0.11551714068796352,
  height: 0.7896486229819564}
- {id: 5, label: LEG_B, length: 0.22861048880155962, volume: 0.22285814401681944,
  height: 0.27786723921989626}
- {id: 6, label: LEG_A, length: 0.2626838908969959, volume: 0.22706301465864623, height: 0.2691186556927298}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
