#pragma once

namespace waymark {

/// QUndoCommand::id() values of the commands that merge with their successor; one enum for all.
enum CommandId : int {
    EditDoorplateTemplateCommandId = 1,
    SetScheduleCommandId = 2,
};

} // namespace waymark
