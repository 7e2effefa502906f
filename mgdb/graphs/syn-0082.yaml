id: syn-0082
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 2
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17738223207408105, volume: 0.1091549295774648, height: 0.690867579908676}
- {id: 1, label: LOWBODY, length: 0.06509146671200018, volume: 0.154470300061237,
  height: 0.6575342465753424}
- {id: 2, label: BODY, length: 0.01976197624172941, volume: 0.020361298224127376,
  height: 0.7602739726027397}
- {id: 3, label: HEAD_UPARM, length: 0.09356811480652169, volume: 0.16151255358236377,
  height: 0.8904109589041096}
- {id: 4, label: LEG_B, length: 0.2787266402755753, volume: 0.23530312308634416, height: 0.2817559153175591}
- {id: 5, label: ARM_A, length: 0.0825370145306472, volume: 0.07072872014696878, height: 0.7228661749209695}
- {id: 6, label: LEG_A, length: 0.28293255535944506, volume: 0.2484690753214942, height: 0.2977963073257893}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
