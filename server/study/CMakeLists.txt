# The paper's study: controller comparisons, the reproduction, its figures and tables.
add_library(vesseltune_study STATIC
  comparison.cpp comparison.h
  paper_figures.cpp paper_figures.h
  paper_results.cpp paper_results.h
  paper_variants.cpp paper_variants.h
  reproduction.cpp reproduction.h
  stress_ablation.cpp stress_ablation.h
  study_runner.cpp study_runner.h)
add_library(vesseltune::study ALIAS vesseltune_study)
target_link_libraries(vesseltune_study PUBLIC vesseltune::codec vesseltune::engine Threads::Threads)
