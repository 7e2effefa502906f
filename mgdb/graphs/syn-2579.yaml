id: syn-2579
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16432749734590835, volume: 0.08815719596388741,
  height: 0.729957805907173}
- {id: 1, label: BODY, length: 0.012619404062414137, volume: 0.021773765268189058,
  height: 0.7876230661040788}
- {id: 2, label: LEG_B, length: 0.2451286502687404, volume: 0.24248539564524693, height: 0.2949917446340121}
- {id: 3, label: HEAD, length: 0.0774656744744134, volume: 0.1082315454062666, height: 0.9047995780590719}
- {id: 4, label: LOWBODY, length: 0.0737563649760005, volume: 0.182793414763675, height: 0.670886075949367}
- {id: 5, label: ARM_A, length: 0.17039907372730603, volume: 0.10355815188528944,
  height: 0.7631686402613312}
- {id: 6, label: LEG_A, length: 0.2563033351452172, volume: 0.2530005310674456, height: 0.2622784810126582}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
