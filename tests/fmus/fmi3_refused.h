/*
 * The FMI 3.0 entry points the project's clocked test FMUs (clocked3.c, early3.c) do not provide:
 * each returns fmi3Error. Included at the end of a test FMU's source; PROVIDES_SHIFT_DECIMAL leaves
 * fmi3GetShiftDecimal to the FMU.
 */
#ifndef FMI3_REFUSED_H
#define FMI3_REFUSED_H

#define REFUSE(name) { return fmi3Error; }
#define GETSET(T, Name)                                                                                          \
    fmi3Status fmi3Get##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, T values[],     \
                             size_t nValues) REFUSE(0)                                                         \
    fmi3Status fmi3Set##Name(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const T values[], \
                             size_t nValues) REFUSE(0)

GETSET(fmi3Float32, Float32)
GETSET(fmi3Int8, Int8)
GETSET(fmi3UInt8, UInt8)
GETSET(fmi3Int16, Int16)
GETSET(fmi3UInt16, UInt16)
GETSET(fmi3UInt32, UInt32)
GETSET(fmi3Int64, Int64)
GETSET(fmi3UInt64, UInt64)
GETSET(fmi3String, String)

fmi3Status fmi3GetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, size_t valueSizes[],
                         fmi3Binary values[], size_t nValues) REFUSE(0)
fmi3Status fmi3SetBinary(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr, const size_t valueSizes[],
                         const fmi3Binary values[], size_t nValues) REFUSE(0)
fmi3Status fmi3GetNumberOfVariableDependencies(fmi3Instance instance, fmi3ValueReference valueReference,
                                               size_t *nDependencies) REFUSE(0)
fmi3Status fmi3GetVariableDependencies(fmi3Instance instance, fmi3ValueReference dependent,
                                       size_t elementIndicesOfDependent[], fmi3ValueReference independents[],
                                       size_t elementIndicesOfIndependents[], fmi3DependencyKind dependencyKinds[],
                                       size_t nDependencies) REFUSE(0)
fmi3Status fmi3GetFMUState(fmi3Instance instance, fmi3FMUState *FMUState) REFUSE(0)
fmi3Status fmi3SetFMUState(fmi3Instance instance, fmi3FMUState FMUState) REFUSE(0)
fmi3Status fmi3FreeFMUState(fmi3Instance instance, fmi3FMUState *FMUState) REFUSE(0)
fmi3Status fmi3SerializedFMUStateSize(fmi3Instance instance, fmi3FMUState FMUState, size_t *size) REFUSE(0)
fmi3Status fmi3SerializeFMUState(fmi3Instance instance, fmi3FMUState FMUState, fmi3Byte serializedState[],
                                 size_t size) REFUSE(0)
fmi3Status fmi3DeserializeFMUState(fmi3Instance instance, const fmi3Byte serializedState[], size_t size,
                                   fmi3FMUState *FMUState) REFUSE(0)
fmi3Status fmi3GetDirectionalDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[],
                                        size_t nUnknowns, const fmi3ValueReference knowns[], size_t nKnowns,
                                        const fmi3Float64 seed[], size_t nSeed, fmi3Float64 sensitivity[],
                                        size_t nSensitivity) REFUSE(0)
fmi3Status fmi3GetAdjointDerivative(fmi3Instance instance, const fmi3ValueReference unknowns[], size_t nUnknowns,
                                    const fmi3ValueReference knowns[], size_t nKnowns, const fmi3Float64 seed[],
                                    size_t nSeed, fmi3Float64 sensitivity[], size_t nSensitivity) REFUSE(0)
fmi3Status fmi3EnterConfigurationMode(fmi3Instance instance) REFUSE(0)
fmi3Status fmi3ExitConfigurationMode(fmi3Instance instance) REFUSE(0)
fmi3Status fmi3GetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   fmi3UInt64 counters[], fmi3UInt64 resolutions[], fmi3IntervalQualifier qualifiers[])
    REFUSE(0)
#ifndef PROVIDES_SHIFT_DECIMAL
fmi3Status fmi3GetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               fmi3Float64 shifts[]) REFUSE(0)
#endif
fmi3Status fmi3GetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                fmi3UInt64 counters[], fmi3UInt64 resolutions[]) REFUSE(0)
fmi3Status fmi3SetIntervalDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                  const fmi3Float64 intervals[]) REFUSE(0)
fmi3Status fmi3SetIntervalFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                   const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]) REFUSE(0)
fmi3Status fmi3SetShiftDecimal(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                               const fmi3Float64 shifts[]) REFUSE(0)
fmi3Status fmi3SetShiftFraction(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                const fmi3UInt64 counters[], const fmi3UInt64 resolutions[]) REFUSE(0)
fmi3Status fmi3EvaluateDiscreteStates(fmi3Instance instance) REFUSE(0)
fmi3Status fmi3EnterContinuousTimeMode(fmi3Instance instance) REFUSE(0)
fmi3Status fmi3CompletedIntegratorStep(fmi3Instance instance, fmi3Boolean noSetFMUStatePriorToCurrentPoint,
                                       fmi3Boolean *enterEventMode, fmi3Boolean *terminateSimulation) REFUSE(0)
fmi3Status fmi3SetTime(fmi3Instance instance, fmi3Float64 time) REFUSE(0)
fmi3Status fmi3SetContinuousStates(fmi3Instance instance, const fmi3Float64 continuousStates[],
                                   size_t nContinuousStates) REFUSE(0)
fmi3Status fmi3GetContinuousStateDerivatives(fmi3Instance instance, fmi3Float64 derivatives[],
                                             size_t nContinuousStates) REFUSE(0)
fmi3Status fmi3GetEventIndicators(fmi3Instance instance, fmi3Float64 eventIndicators[], size_t nEventIndicators)
    REFUSE(0)
fmi3Status fmi3GetContinuousStates(fmi3Instance instance, fmi3Float64 continuousStates[], size_t nContinuousStates)
    REFUSE(0)
fmi3Status fmi3GetNominalsOfContinuousStates(fmi3Instance instance, fmi3Float64 nominals[],
                                             size_t nContinuousStates) REFUSE(0)
fmi3Status fmi3GetNumberOfEventIndicators(fmi3Instance instance, size_t *nEventIndicators) REFUSE(0)
fmi3Status fmi3GetNumberOfContinuousStates(fmi3Instance instance, size_t *nContinuousStates) REFUSE(0)
fmi3Status fmi3GetOutputDerivatives(fmi3Instance instance, const fmi3ValueReference vr[], size_t nvr,
                                    const fmi3Int32 orders[], fmi3Float64 values[], size_t nValues) REFUSE(0)
fmi3Status fmi3ActivateModelPartition(fmi3Instance instance, fmi3ValueReference clockReference,
                                      fmi3Float64 activationTime) REFUSE(0)

#endif
