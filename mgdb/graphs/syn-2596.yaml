id: syn-2596
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1759398278105294, volume: 0.08786433492315844, height: 0.6389724310776942}
- {id: 1, label: LOWBODY, length: 0.08052952655549052, volume: 0.2036036036036036,
  height: 0.6913377192982456}
- {id: 2, label: BODY, length: 0.01586778482687786, volume: 0.013248542660307366,
  height: 0.817251461988304}
- {id: 3, label: HEAD, length: 0.06413917944682018, volume: 0.10238473767885532, height: 0.9141081871345028}
- {id: 4, label: ARM_A, length: 0.16744902864675193, volume: 0.08627450980392157,
  height: 0.9525767543859649}
- {id: 5, label: LEG_B, length: 0.23422877601832787, volume: 0.25098039215686274,
  height: 0.3925438596491228}
- {id: 6, label: LEG_A, length: 0.2618458766952023, volume: 0.2556438791732909, height: 0.26857585139318885}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
