id: syn-1963
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+kick_r+walk_r+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: kick_r
  left_arm_pose: walk_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.265280208916303, volume: 0.23464850033115717,
  height: 0.8955022892539725}
- {id: 1, label: LEG_B, length: 0.2375036241592419, volume: 0.23493234932349322, height: 0.39417132764203705}
- {id: 2, label: BODY, length: 0.09055088475933841, volume: 0.18790803292648312, height: 0.6589724497393894}
- {id: 3, label: LEG_A, length: 0.25081700673800267, volume: 0.24051471283943607,
  height: 0.25088607594936707}
- {id: 4, label: ARM_A, length: 0.15584827542711416, volume: 0.1019964045794304, height: 0.6686256781193489}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
