id: syn-2712
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.19030646552639396, volume: 0.09845273420941078,
  height: 0.7522865853658538}
- {id: 1, label: LEG_B, length: 0.2452436955967586, volume: 0.2461848240779992, height: 0.45909012281612166}
- {id: 2, label: BODY, length: 0.01351216523589048, volume: 0.013035184400169564,
  height: 0.7926829268292683}
- {id: 3, label: HEAD_UPARM, length: 0.08253208799436228, volume: 0.14783806697753288,
  height: 0.9024390243902439}
- {id: 4, label: ARM_A, length: 0.10704065939205618, volume: 0.09050445103857568,
  height: 0.7280487804878047}
- {id: 5, label: LOWBODY, length: 0.0822864717367061, volume: 0.15515048749470117,
  height: 0.6885162601626017}
- {id: 6, label: LEG_A, length: 0.27907845451783236, volume: 0.24883425180161087,
  height: 0.2706703482129161}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
