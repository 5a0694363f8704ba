using System;

namespace SpringGrid.Native
{
    /// <summary>The status codes of the C ABI; the numbers never change (README, "The C ABI").</summary>
    public enum Status : uint
    {
        Ok = 0,
        NullPointer = 1,
        InvalidArgument = 2,
        InvalidGeometry = 3,
        BufferTooSmall = 4,
        Cancelled = 5,
        Failed = 6,
        /// <summary>A springgrid bug: please report it with the message.</summary>
        Panic = 7,
    }

    /// <summary>A libspringgrid call returned a status other than <see cref="Status.Ok"/>.
    /// <see cref="Exception.Message"/> names the call and status and includes the native last-error
    /// text (<see cref="NativeMessage"/>), which says what was wrong and how to fix it.</summary>
    [Serializable]
    public sealed class SpringGridException : Exception
    {
        public Status Status { get; }
        public string StatusName { get; }
        public string Function { get; }
        public string NativeMessage { get; }

        public SpringGridException(string function, Status status, string statusName, string nativeMessage)
            : base(function + " failed (" + statusName + "): " + nativeMessage)
        {
            Function = function;
            Status = status;
            StatusName = statusName;
            NativeMessage = nativeMessage;
        }

        /// <summary>True for statuses that mean "the input is not usable" (fix the input),
        /// as opposed to a cancellation, a failed computation or a springgrid bug.</summary>
        public bool IsInputError
        {
            get { return Status == Status.NullPointer || Status == Status.InvalidArgument || Status == Status.InvalidGeometry; }
        }
    }
}
