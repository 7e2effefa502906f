id: syn-1796
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23021127280069212, volume: 0.10269016697588126,
  height: 0.7582417582417581}
- {id: 1, label: BODY_LEGS, length: 0.42797671374503216, volume: 0.6822820037105751,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.1116007406535836, volume: 0.11372912801484232, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.2302112728006922, volume: 0.10129870129870129, height: 0.7582417582417581}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
