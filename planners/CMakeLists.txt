# Planners (ERRT and the baselines) are part of the errt library.
target_sources(errt PRIVATE
)
